#pragma once
/// \file
/// Internal: one runtime-dispatched entry point per basis family (each compiled for every
/// Highway target in its own translation unit, so the families build in parallel).

#include "noise_plan.h"
#include "texgen/procedural/noise.hpp"

namespace texgen::procedural::detail {

/// Batch evaluation of plan (main.basis selects the family); see evaluate().
using BatchKernel = void (*)(const NoisePlan& plan, const PointBatch& points,
                             const SampleBatch& out);
/// Value and gradient at one point, through the same kernels as the batch.
using PointKernelFn = void (*)(const NoisePlan& plan, const double* position, float footprint,
                               NoiseSample* out);

void gradient_batch(const NoisePlan& plan, const PointBatch& points, const SampleBatch& out);
void gradient_point(const NoisePlan& plan, const double* position, float footprint,
                    NoiseSample* out);
void simplex_batch(const NoisePlan& plan, const PointBatch& points, const SampleBatch& out);
void simplex_point(const NoisePlan& plan, const double* position, float footprint,
                   NoiseSample* out);
void value_batch(const NoisePlan& plan, const PointBatch& points, const SampleBatch& out);
void value_point(const NoisePlan& plan, const double* position, float footprint, NoiseSample* out);
void cellular_batch(const NoisePlan& plan, const PointBatch& points, const SampleBatch& out);
void cellular_point(const NoisePlan& plan, const double* position, float footprint,
                    NoiseSample* out);

}  // namespace texgen::procedural::detail
