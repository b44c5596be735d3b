#pragma once
// The stride table (*.strides.csv, docs/FORMATS.md): one row per stride and foot, from gait::find_strides.
// Columns: foot (left/right), start_s, end_s, ic_s, tc_s, then the parameters in
// gait::stride_parameter_columns() order (stride_length_m ... turning_deg). A value that is not known (stride
// width with one foot) is an empty field.

#include <string>
#include <vector>

#include "mmocap/gait/strides.hpp"
#include "mmocap/io/recording_csv.hpp"

namespace mmocap {

// Times with six decimals (1 us), lengths and speeds with four (0.1 mm), cadence and angles with two.
void write_strides_csv(const std::vector<gait::Stride>& strides, const std::string& path,
                       const WriteOptions& options = {});

}  // namespace mmocap
