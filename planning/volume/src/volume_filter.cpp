#include "volume_filter.hpp"

#include <cmath>
#include <cstring>

#include "calvaria/planning/common/error.hpp"

namespace calvaria {
namespace {

std::vector<float> gaussianKernel(double sigmaVoxels) {
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigmaVoxels)));
  std::vector<float> kernel(static_cast<std::size_t>(2 * radius + 1));
  double sum = 0.0;
  for (int i = -radius; i <= radius; ++i) sum += std::exp(-0.5 * i * i / (sigmaVoxels * sigmaVoxels));
  for (int i = -radius; i <= radius; ++i)
    kernel[static_cast<std::size_t>(i + radius)] = static_cast<float>(std::exp(-0.5 * i * i / (sigmaVoxels * sigmaVoxels)) / sum);
  return kernel;
}

// Convolves along one axis; `stride` is the distance between neighbours along it.
void convolveAxis(std::vector<float>& values, const std::array<int, 3>& size, int axis, const std::vector<float>& kernel) {
  const int radius = static_cast<int>(kernel.size() / 2);
  const int n = size[static_cast<std::size_t>(axis)];
  const std::size_t stride = axis == 0 ? 1 : axis == 1 ? static_cast<std::size_t>(size[0])
                                                       : static_cast<std::size_t>(size[0]) * static_cast<std::size_t>(size[1]);
  std::vector<float> line(static_cast<std::size_t>(n));
  const std::size_t total = values.size();
  for (std::size_t start = 0; start < total; ++start) {
    // Visit each line once: from the voxels whose coordinate along `axis` is 0.
    if ((start / stride) % static_cast<std::size_t>(n) != 0) continue;
    for (int i = 0; i < n; ++i) line[static_cast<std::size_t>(i)] = values[start + static_cast<std::size_t>(i) * stride];
    for (int i = 0; i < n; ++i) {
      float sum = 0.0f;
      for (int k = -radius; k <= radius; ++k) {
        const int j = std::clamp(i + k, 0, n - 1);
        sum += kernel[static_cast<std::size_t>(k + radius)] * line[static_cast<std::size_t>(j)];
      }
      values[start + static_cast<std::size_t>(i) * stride] = sum;
    }
  }
}

}  // namespace

Volume gaussianSmoothed(const Volume& volume, double sigmaMm) {
  if (!std::isfinite(sigmaMm) || sigmaMm <= 0.0) throw Error("the smoothing sigma must be a positive number of mm");
  std::vector<float> values(volume.voxelCount());
  for (std::size_t v = 0; v < values.size(); ++v) values[v] = static_cast<float>(volume.value(v));
  for (int axis = 0; axis < 3; ++axis)
    convolveAxis(values, volume.size, axis, gaussianKernel(sigmaMm / volume.spacing[axis]));
  Volume smoothed = volume;
  smoothed.type = ScalarType::Float32;
  smoothed.data.resize(values.size() * sizeof(float));
  std::memcpy(smoothed.data.data(), values.data(), smoothed.data.size());
  return smoothed;
}

}  // namespace calvaria
