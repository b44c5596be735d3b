// The HDF5 recording's layout fuzzed instead of its bytes (as fuzz_broad_hdf5_layout does for BROAD): the
// fuzzer's bytes choose the format mark, the sensors' and extra columns' names, which datasets exist, their ranks,
// shapes, element types and values (any double, NaN and inf included); the file is written through HDF5, read as
// a recording (io/recording_hdf5.hpp) and screened. This reaches every check of the reader without HDF5's parser
// of corrupt files (docs/RELIABILITY.md, "Fuzzing").
#include <fuzzer/FuzzedDataProvider.h>
#include <hdf5.h>

#include <string>
#include <vector>

#include "fuzz_input.hpp"
#include "mmocap/io/recording_hdf5.hpp"

namespace {

hid_t file_type(std::uint8_t pick) {
  switch (pick % 4) {
    case 0: return H5T_IEEE_F64LE;
    case 1: return H5T_IEEE_F32LE;
    case 2: return H5T_STD_I32LE;
    default: return H5T_C_S1;  // not numbers at all
  }
}

void write_text(hid_t object, const char* name, const std::string& text) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, text.empty() ? 1 : text.size());
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const std::string stored = text.empty() ? std::string(1, '\0') : text;
  if (attr >= 0) {
    H5Awrite(attr, type, stored.data());
    H5Aclose(attr);
  }
  H5Sclose(space);
  H5Tclose(type);
}

void write_dataset(hid_t file, const std::string& name, FuzzedDataProvider& in) {
  if (in.ConsumeIntegralInRange<int>(0, 9) == 0) return;  // missing
  const int rank = in.ConsumeIntegralInRange<int>(1, 3);
  hsize_t dims[3] = {in.ConsumeIntegralInRange<hsize_t>(0, 40), in.ConsumeIntegralInRange<hsize_t>(1, 4),
                     in.ConsumeIntegralInRange<hsize_t>(1, 2)};
  const hid_t type = file_type(in.ConsumeIntegral<std::uint8_t>());
  const hid_t space = H5Screate_simple(rank, dims, nullptr);
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const hid_t dset = H5Dcreate2(file, name.c_str(), type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  hsize_t count = 1;
  for (int k = 0; k < rank; ++k) count *= dims[k];
  if (dset >= 0 && type != H5T_C_S1 && count > 0) {
    std::vector<double> values(count);
    double t = 0.0;
    for (double& v : values) v = in.ConsumeBool() ? (t += 0.01) : in.ConsumeFloatingPoint<double>();
    H5Dwrite(dset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  }
  if (dset >= 0) H5Dclose(dset);
  H5Pclose(lcpl);
  H5Sclose(space);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mmocap::fuzz::write_input(nullptr, 0, "rec.h5");
  FuzzedDataProvider in(data, size);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) std::abort();
  if (in.ConsumeIntegralInRange<int>(0, 9) != 0) {
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(file, "mmocap_recording", H5T_STD_I32LE, space, H5P_DEFAULT, H5P_DEFAULT);
    const int version = in.ConsumeIntegralInRange<int>(0, 9) == 0 ? 2 : 1;
    if (attr >= 0) {
      H5Awrite(attr, H5T_NATIVE_INT, &version);
      H5Aclose(attr);
    }
    H5Sclose(space);
  }
  // Names from a small vocabulary, or any bytes (a '/' or '.' among them must be refused, not followed).
  const std::vector<std::string> vocabulary = {"pelvis", "foot_l", "foot_r", "thigh_l", "x"};
  std::vector<std::string> sensors;
  const int n_sensors = in.ConsumeIntegralInRange<int>(0, 3);
  for (int s = 0; s < n_sensors; ++s) {
    sensors.push_back(in.ConsumeBool() ? vocabulary[in.ConsumeIntegralInRange<std::size_t>(0, 4)]
                                       : in.ConsumeRandomLengthString(12));
  }
  std::string list;
  for (const std::string& s : sensors) list += (list.empty() ? "" : ",") + s;
  if (in.ConsumeIntegralInRange<int>(0, 9) != 0) write_text(file, "sensors", list);
  if (in.ConsumeIntegralInRange<int>(0, 9) != 0) write_text(file, "metadata", in.ConsumeRandomLengthString(40));
  const bool extra = in.ConsumeBool();
  if (in.ConsumeIntegralInRange<int>(0, 9) != 0) write_text(file, "extra", extra ? "temperature" : "");
  write_dataset(file, "time", in);
  for (const std::string& s : sensors) {
    if (s.empty() || s.find_first_of("/.,") != std::string::npos) continue;
    for (const char* channel : {"/acc", "/gyr", "/mag"}) write_dataset(file, s + channel, in);
  }
  if (extra) write_dataset(file, "extra/temperature", in);
  H5Fclose(file);
  mmocap::fuzz::expect_input_error_at_most([&] {
    mmocap::Recording rec = mmocap::read_recording_hdf5(path);
    mmocap::fuzz::screen(rec);
  });
  return 0;
}
