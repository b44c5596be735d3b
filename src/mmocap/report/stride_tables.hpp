#pragma once
// The stride parameters as report tables (html_report.hpp's Table): the summary (mean, SD, coefficient of
// variation, each foot's mean, left/right asymmetry; gait/stride_summary.hpp) and one row per stride and foot
// (the columns of the stride CSV, stride_csv.hpp). `mmocap gait` prints the summary table, `mmocap report`
// shows both. Units are the column names' (m, s, steps per minute, m/s, degrees), CV and asymmetry in %.

#include <string>
#include <string_view>
#include <vector>

#include "mmocap/gait/strides.hpp"
#include "mmocap/report/html_report.hpp"

namespace mmocap::report {

// A parameter's value as the tables show it: cadence and angles with one decimal, the rest with three; "-" for
// a value that is not known (NaN).
std::string stride_value_text(double value, std::string_view column);

// Caption "N strides (L left, R right)", one row per parameter.
Table stride_summary_table(const std::vector<gait::Stride>& strides);

// foot, start_s, ic_s, tc_s, end_s, then the parameters; one row per stride, in start order.
Table stride_rows_table(const std::vector<gait::Stride>& strides);

// The table as fixed-width text (right-aligned columns under the caption), for a terminal.
std::string table_text(const Table& table);

}  // namespace mmocap::report
