#pragma once
// The umbrella header of mmocap::estimator: everything needed to estimate lower-body motion and displacement from
// seven IMUs in memory (Eigen only; no file I/O). Readers and writers (mmocap/io/), the simulator
// (mmocap/simulation/), error metrics (mmocap/evaluation/) and reports (mmocap/report/) are separate targets
// with their own headers (docs/ARCHITECTURE.md).

#include "mmocap/core/body.hpp"
#include "mmocap/core/error.hpp"
#include "mmocap/core/physics.hpp"
#include "mmocap/core/progress.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/core/rotation_math.hpp"
#include "mmocap/core/segment.hpp"
#include "mmocap/core/trajectory.hpp"
#include "mmocap/pipeline/estimate.hpp"
#include "mmocap/pipeline/parameters.hpp"
#include "mmocap/pipeline/pipeline.hpp"
#include "mmocap/pipeline/streaming_estimator.hpp"
