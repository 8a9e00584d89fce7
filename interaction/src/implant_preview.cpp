#include "calvaria/interaction/implant_preview.hpp"

#include <chrono>
#include <exception>
#include <utility>

namespace calvaria::interaction {

ImplantPreview::ImplantPreview() : worker_([this] { work(); }) {}

ImplantPreview::~ImplantPreview() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    pending_.reset();
  }
  changed_.notify_all();
  worker_.join();
}

std::uint64_t ImplantPreview::request(std::shared_ptr<const TriMesh> skull, const ImplantDesignOptions& options, const ReferenceKey& referenceKey) {
  std::uint64_t number = 0;
  {
    const std::lock_guard lock(mutex_);
    number = ++requested_;
    pending_ = Request{number, std::move(skull), options, referenceKey, std::chrono::steady_clock::now()};
  }
  changed_.notify_all();
  return number;
}

std::optional<PreviewResult> ImplantPreview::take() {
  const std::lock_guard lock(mutex_);
  return std::exchange(finished_, std::nullopt);
}

PreviewResult ImplantPreview::waitFor(std::uint64_t number) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return finished_ && finished_->request >= number; });
  return *std::exchange(finished_, std::nullopt);
}

bool ImplantPreview::busy() const {
  const std::lock_guard lock(mutex_);
  return working_ || pending_.has_value();
}

void ImplantPreview::work() {
  for (;;) {
    Request next;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stopping_ || pending_.has_value(); });
      if (stopping_) return;
      next = std::move(*pending_);
      pending_.reset();
      working_ = true;
    }
    PreviewResult result = design(next);
    {
      const std::lock_guard lock(mutex_);
      finished_ = std::move(result);
      working_ = false;
    }
    changed_.notify_all();
  }
}

PreviewResult ImplantPreview::design(const Request& request) {
  PreviewResult result;
  result.request = request.number;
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
