// mmocap_fuzz_make_broad_seed TRIAL.hdf5 ROWS OUT.hdf5: the first ROWS samples of a BROAD trial as a small HDF5
// file in the same layout, a seed for fuzz_broad_hdf5 (a whole trial is megabytes, too large to mutate quickly).
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <string>

#include "mmocap/core/error.hpp"
#include "mmocap/io/broad_hdf5.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s TRIAL.hdf5 ROWS OUT.hdf5\n", argv[0]);
    return 2;
  }
  try {
    mmocap::BroadTrial trial = mmocap::read_broad_hdf5(argv[1]);
    const auto rows = std::min<std::size_t>(std::strtoul(argv[2], nullptr, 10), trial.samples.size());
    trial.time_s.resize(rows);
    trial.samples.resize(rows);
    trial.q_ES_opt.resize(rows);
    trial.movement.resize(rows);
    mmocap::write_broad_hdf5(trial, argv[3], true);
  } catch (const mmocap::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
