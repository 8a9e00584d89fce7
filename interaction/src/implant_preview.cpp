#include "calvaria/interaction/implant_preview.hpp"

#include <chrono>
#include <exception>
#include <optional>
#include <utility>

namespace calvaria::interaction {

ImplantPreview::ImplantPreview() : worker_([this](const Request& request) { return design(request); }) {}

ImplantPreview::~ImplantPreview() = default;

std::uint64_t ImplantPreview::request(std::shared_ptr<const TriMesh> skull, const ImplantDesignOptions& options, const ReferenceKey& referenceKey) {
  return worker_.request(Request{std::move(skull), options, referenceKey, std::chrono::steady_clock::now()});
}

PreviewResult ImplantPreview::design(const Request& request) {
  PreviewResult result;
  try {
    ImplantDesignOptions options = request.options;
    const bool reuse = fitted_ && fitted_->key == request.referenceKey;
    if (reuse) {
      // The reference as fitted before, given as a mesh: no symmetry search, no fit.
      options.referenceMethod = ReferenceMethod::Mesh;
      options.referenceMesh = fitted_->mesh;
      options.defectCentre = fitted_->defectCentre;
      options.symmetryPlane = fitted_->symmetryPlane;
      options.located = fitted_->located;
    }
    if (indexedSkull_ != request.skull) {
      skullIndex_ = std::make_unique<SurfaceIndex>(*request.skull);
      indexedSkull_ = request.skull;
    }
    ImplantDesign made = designImplant(*skullIndex_, options);
    if (reuse) {
      made.referenceMethod = fitted_->method;
      made.referenceReason = fitted_->reason;
      if (!made.symmetryPlane) made.symmetryPlane = fitted_->symmetryPlane;
    } else {
      fitted_ = FittedReference{request.referenceKey, made.referenceMesh, made.patch.centre, made.symmetryPlane, made.referenceMethod, made.referenceReason,
                               LocatedDefect{made.patch, made.defectRadius, made.borderGuide}};
    }
    result.templateReused = reuse;
    result.design = std::move(made);
  } catch (const std::exception& error) {
    result.problem = error.what();
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - request.asked).count();
  return result;
}

}  // namespace calvaria::interaction
