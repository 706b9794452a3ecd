// denoise.h — Intel Open Image Denoise's "RT" filter on a linear HDR film.
//
// OIDN (A. T. Áfra, "Intel Open Image Denoise", https://www.openimagedenoise.org:
// a convolutional U-Net trained on path-traced images) takes the noisy
// radiance and, optionally, the albedo and the normal AOVs, which keep the
// edges and the textures that the noise would hide. vkray's AOVs are
// averaged over the same samples as the radiance, so they are noisy where
// the radiance is (depth of field, motion blur, glass): as OIDN's
// documentation recommends for noisy auxiliary images, each is first
// denoised by an "RT" filter of its own ("prefiltering"), and the main
// filter is told so with cleanAux. The radiance is denoised in HDR mode,
// before any tone mapping.
#pragma once

#include <string>

#include "core/image.h"
#include "render/oidn_library.h"

namespace vkray {

/// An OIDN device (the default one: a supported GPU, else the CPU) and the
/// filters run on it. Move-only; releases the device when destroyed.
class Denoiser {
public:
  /// Loads OIDN (load_oidn) and creates and commits its default device.
  /// Throws RuntimeError when OIDN is absent or the device fails.
  Denoiser();
  ~Denoiser();
  Denoiser(const Denoiser&) = delete;
  Denoiser& operator=(const Denoiser&) = delete;
  Denoiser(Denoiser&& other) noexcept;
  Denoiser& operator=(Denoiser&& other) noexcept;

  /// "Intel Open Image Denoise 2.5.1, CPU device".
  std::string description() const;

  /// `color` denoised (rgb; alpha copied from `color`). `albedo` and
  /// `normal` (rgb, either may be null; a normal needs an albedo, as OIDN
  /// takes it only with one) are prefiltered first. Every image given must
  /// be the size of `color`. Throws InputError for a normal without an
  /// albedo or a size mismatch, RuntimeError for an OIDN failure.
  Image denoise(const Image& color, const Image* albedo = nullptr,
                const Image* normal = nullptr) const;

private:
  const OidnLibrary* lib_ = nullptr;
  OIDNDevice device_ = nullptr;
};

} // namespace vkray
