#include "calvaria/interaction/plate_preview.hpp"

#include <exception>
#include <utility>

namespace calvaria::interaction {

PlatePreview::PlatePreview() : worker_(&PlatePreview::plate) {}

PlatePreview::~PlatePreview() = default;

std::uint64_t PlatePreview::request(std::shared_ptr<const TriMesh> skull, std::shared_ptr<const TriMesh> defectSurface, const PlateOptions& options) {
  return worker_.request(Request{std::move(skull), std::move(defectSurface), options, std::chrono::steady_clock::now()});
}

PlatePreviewResult PlatePreview::plate(const Request& request) {
  PlatePreviewResult result;
  try {
    result.plate = makePlate(*request.skull, *request.defectSurface, request.options);
  } catch (const std::exception& error) {
    result.problem = error.what();
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - request.asked).count();
  return result;
}

}  // namespace calvaria::interaction
