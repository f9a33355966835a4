// The Kinect v1 sensor model (docs/design.md section 4): axial depth noise that
// grows with depth, disparity quantisation, readings lost at depth edges and
// out of range; colour noise and per-scene white balance and exposure.
#pragma once

#include <random>

#include "core/camera.h"
#include "datagen/config.h"
#include "datagen/renderer.h"

namespace actsee::datagen {

// Axial depth sigma (m) at depth z_m: (a + b (z - 0.4)^2) mm.
double DepthSigmaM(const SensorOptions& options, double z_m);

// The depth a Kinect reports for a true depth: disparity quantised to
// 1 / disparity_subpixel pixel with focal fx and the baseline, then to 1 mm.
double QuantiseDepthM(const SensorOptions& options, double fx, double z_m);

// Applies the model in place to the pixels of `region` (colour and depth).
// Noise draws come from a generator seeded once from rng, so the result
// depends only on rng's state. The instance image is left untouched (it is
// the ground truth). Does nothing when options.enabled is false.
void ApplySensorModel(const SensorOptions& options, const core::Camera& camera,
                      const PixelRect& region, std::mt19937_64& rng, Frame* frame);

}  // namespace actsee::datagen
