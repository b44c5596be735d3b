// A BROAD trial's layout fuzzed instead of its bytes: the fuzzer's bytes choose which of the five datasets and the
// sampling_rate attribute exist, their ranks, shapes, element types and values (any double, NaN and inf included),
// the file is written through HDF5 and read as a trial, then as a recording. This reaches every check of
// io/broad_hdf5.cpp without going through HDF5's parser of corrupt files, which fuzz_broad_hdf5 exercises and
// where Debian's HDF5 1.10.8 itself has memory errors (docs/RELIABILITY.md).
#include <fuzzer/FuzzedDataProvider.h>
#include <hdf5.h>

#include <vector>

#include "fuzz_input.hpp"
#include "mmocap/io/broad_hdf5.hpp"

namespace {

// The element types a writer may have used.
hid_t file_type(std::uint8_t pick) {
  switch (pick % 5) {
    case 0: return H5T_IEEE_F64LE;
    case 1: return H5T_IEEE_F32LE;
    case 2: return H5T_STD_I32LE;
    case 3: return H5T_STD_U8LE;
    default: return H5T_C_S1;  // not numbers at all
  }
}

void write_dataset(hid_t file, const char* name, FuzzedDataProvider& in) {
  if (in.ConsumeIntegralInRange<int>(0, 7) == 0) return;  // missing
  const int rank = in.ConsumeIntegralInRange<int>(1, 3);
  hsize_t dims[3] = {in.ConsumeIntegralInRange<hsize_t>(0, 40), in.ConsumeIntegralInRange<hsize_t>(0, 5),
                     in.ConsumeIntegralInRange<hsize_t>(1, 2)};
  const hid_t type = file_type(in.ConsumeIntegral<std::uint8_t>());
  const hid_t space = H5Screate_simple(rank, dims, nullptr);
  const hid_t dset = H5Dcreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  hsize_t count = 1;
  for (int k = 0; k < rank; ++k) count *= dims[k];
  if (dset >= 0 && type != H5T_C_S1 && count > 0) {
    std::vector<double> values(count);
    for (double& v : values) v = in.ConsumeFloatingPoint<double>();  // converted to the file type by HDF5
    H5Dwrite(dset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  }
  if (dset >= 0) H5Dclose(dset);
  H5Sclose(space);
}

void write_rate(hid_t file, FuzzedDataProvider& in) {
  if (in.ConsumeIntegralInRange<int>(0, 7) == 0) return;  // missing
  const hsize_t n = in.ConsumeIntegralInRange<hsize_t>(1, 2);
  const hid_t space = in.ConsumeBool() ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
  const hid_t type = file_type(in.ConsumeIntegral<std::uint8_t>());
  const hid_t attr = H5Acreate2(file, "sampling_rate", type, space, H5P_DEFAULT, H5P_DEFAULT);
  const double rate[2] = {in.ConsumeFloatingPoint<double>(), in.ConsumeFloatingPoint<double>()};
  if (attr >= 0 && type != H5T_C_S1) H5Awrite(attr, H5T_NATIVE_DOUBLE, rate);
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mmocap::fuzz::write_input(nullptr, 0, "trial.hdf5");
  FuzzedDataProvider in(data, size);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) std::abort();
  write_rate(file, in);
  for (const char* name : {"imu_gyr", "imu_acc", "imu_mag", "opt_quat", "movement"}) write_dataset(file, name, in);
  H5Fclose(file);
  mmocap::fuzz::expect_input_error_at_most(
      [&] { mmocap::fuzz::screen(mmocap::to_recording(mmocap::read_broad_hdf5(path))); });
  return 0;
}
