#include "mmocap/simulation/sampling.hpp"

namespace mmocap::sim {

std::optional<Sampling> find_sampling(std::string_view n) {
  if (n == "mean") return Sampling::mean;
  if (n == "point") return Sampling::point;
  return std::nullopt;
}

std::string_view name(Sampling s) { return s == Sampling::point ? "point" : "mean"; }

std::string_view description(Sampling s) { return s == Sampling::point ? "point samples" : "interval means"; }

}  // namespace mmocap::sim
