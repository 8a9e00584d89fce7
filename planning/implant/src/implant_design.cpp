#include "calvaria/planning/implant/implant_design.hpp"

#include <fmt/format.h>

#include <cmath>

#include "calvaria/planning/common/error.hpp"
#include "bent_sphere_reference.hpp"
#include "calvaria/planning/implant/reference_surface.hpp"
#include "calvaria/planning/implant/symmetry_plane.hpp"
#include "calvaria/planning/mesh/mesh_repair.hpp"
#include "calvaria/planning/mesh/primitive_meshes.hpp"
#include "calvaria/planning/mesh/surface_sampling.hpp"

namespace calvaria {
namespace {

// The patch frame at a point near the defect: the sphere through the outer table around it gives the
// outward axis, and the point is moved along it onto that sphere.
DefectPatch patchFromSphere(const SphereFit& sphere, const Eigen::Vector3d& near) {
  const Eigen::Vector3d axis = (near - sphere.centre).normalized();
  return DefectPatch::from(sphere.centre + sphere.radius * axis, axis);
}

// The near half of the sphere's outer surface, all that the border's rays along the axis can meet:
// a quarter of the sphere reference's faces, so that each pass below indexes it quickly.
TriMesh guideSphere(const SphereFit& sphere, const Eigen::Vector3d& axis) {
  const int segments = sphereReferenceSegments(sphere.radius);
  const TriMesh mesh = sphereMesh(sphere.centre, sphere.radius, segments / 2, segments);
  std::vector<bool> nearSide(static_cast<std::size_t>(mesh.F.rows()));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    nearSide[static_cast<std::size_t>(f)] = (faceCentroid(mesh, f) - sphere.centre).dot(axis) >= 0.0;
  return keptFaces(mesh, nearSide);
}

// Centres the patch on the defect: traces the border near the sphere through the bone around it and
// moves the centre to the border's centroid, up to six times. Each pass moves it by about 60 % of
// the offset left (the border is traced from the old centre): a 45 mm defect found 8 mm off its
// middle needs five passes to come within 0.5 mm.
LocatedDefect locateDefect(const SurfaceIndex& skull, Eigen::Vector3d centre, const ImplantDesignOptions& options) {
  LocatedDefect located;
  double& radius = located.radius;
  DefectPatch& patch = located.patch;
  for (int pass = 0; pass < 6; ++pass) {
    // First pass: the defect's size is unknown, so all the bone within 60 mm steers the axis.
    const DefectRegion region = pass == 0 ? DefectRegion{centre, 2.0, 60.0} : DefectRegion{centre, radius + 2.0, options.referenceRingWidth};
    const SphereFit sphere = fitRingSphere(skull, region).sphere;
    patch = patchFromSphere(sphere, centre);
    located.guide = guideSphere(sphere, patch.axis);
    MarkerProposalOptions probe = options.proposal;
    probe.spacing = std::max(probe.spacing, 6.0);  // to find the centre and the size, coarse is enough
    const DefectBorder border = traceDefectBorder(skull, SurfaceIndex(located.guide), patch, probe);
    radius = border.rimRadiusMax();  // the ring the templates are fitted on begins beyond the wall
    centre = patch.lift(border.centroid(), 0.0);
    if (border.centroid().norm() < 0.5) break;
  }
  return located;
}

// The gap between the implant's side wall and the defect's wall, at each wall face's centroid and
// near its corners, and the bone the template predicts: the mean of the outside's and the inside's
// area by the bone's thickness at the border.
void measureConfidence(ImplantDesign& design, const SurfaceIndex& skull) {
  const TriMesh& mesh = design.solid.mesh;
  double sum = 0.0, wallArea = 0.0;
  int count = 0;
  design.sideWallGapMax = 0.0;
  for (Eigen::Index f = design.solid.sideWallFaceStart; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    wallArea += 0.5 * (b - a).cross(c - a).norm();
    for (const Eigen::Vector3d& p : {Eigen::Vector3d((a + b + c) / 3.0), Eigen::Vector3d((4.0 * a + b + c) / 6.0),
                                     Eigen::Vector3d((a + 4.0 * b + c) / 6.0), Eigen::Vector3d((a + b + 4.0 * c) / 6.0)}) {
      const auto nearest = skull.closestPoint(p, 30.0);
      const double d = nearest ? nearest->distance : 30.0;
      sum += d;
      ++count;
      design.sideWallGapMax = std::max(design.sideWallGapMax, d);
    }
  }
  design.sideWallGapMean = count > 0 ? sum / count : 0.0;
  const double innerArea = std::max(0.0, design.solid.area - design.solid.outerArea - wallArea);
  design.predictedBoneVolume = 0.5 * (design.solid.outerArea + innerArea) * design.medianBoneThickness;
}

constexpr std::size_t kCandidatesTried = 4;  // defects found, the likeliest first, that a design is tried on

// The design about a defect near `hint`, once the symmetry plane is known (defined below).
ImplantDesign designAt(const SurfaceIndex& skullIndex, ImplantDesign design, const Eigen::Vector3d& hint, const ImplantDesignOptions& options);

}  // namespace

ImplantDesign designImplant(const TriMesh& skull, const ImplantDesignOptions& options) {
  checkSmoothingOptions(options.smoothing);  // before the index is built, so a typo is reported at once
  return designImplant(SurfaceIndex(skull), options);
}

ImplantDesign designImplant(const SurfaceIndex& skullIndex, const ImplantDesignOptions& options) {
  checkSmoothingOptions(options.smoothing);  // before any work, so a typo is reported at once
  const TriMesh& skull = skullIndex.mesh();
  ImplantDesign design;
  const bool needPlane = options.referenceMethod == ReferenceMethod::Automatic || options.referenceMethod == ReferenceMethod::Mirror ||
                         !options.defectCentre;
  if (options.symmetryPlane) {
    design.symmetryPlane = options.symmetryPlane;
  } else if (needPlane) {
    SymmetryPlaneOptions planeOptions;
    if (options.defectCentre) {
      planeOptions.excludeCentre = options.defectCentre;
      planeOptions.excludeRadius = 60.0;
    }
    design.symmetryPlane = estimateSymmetryPlane(skull, planeOptions).plane;
  }

  if (options.located) return designAt(skullIndex, std::move(design), options.located->patch.centre, options);
  if (options.defectCentre) {
    const Eigen::Vector3d& hint = *options.defectCentre;
    if (!hint.allFinite()) throw Error("implant: the defect centre must be three finite numbers");
    if (!skullIndex.closestPoint(hint, 60.0))
      throw Error(fmt::format("implant: the defect centre ({:.1f}, {:.1f}, {:.1f}) is more than 60 mm from the skull", hint.x(),
                              hint.y(), hint.z()));
    return designAt(skullIndex, std::move(design), hint, options);
  }
  // Found without help: the likeliest defect first; where its border or its template cannot be
  // made (an opening that is not the defect), the next, and when none can, all of them by name.
  const std::vector<FoundDefect> candidates = findDefectCandidates(skullIndex, *design.symmetryPlane, options.search);
  if (candidates.empty()) throw noDefectFound(options.search);
  std::string firstRefusal;
  for (std::size_t i = 0; i < std::min<std::size_t>(candidates.size(), kCandidatesTried); ++i) {
    ImplantDesign attempt = design;
    attempt.found = candidates[i];
    attempt.foundAlso.assign(candidates.begin(), candidates.end());
    attempt.foundAlso.erase(attempt.foundAlso.begin() + static_cast<std::ptrdiff_t>(i));
    try {
      return designAt(skullIndex, std::move(attempt), candidates[i].centre, options);
    } catch (const FoldedSolidError&) {
      throw;  // the defect was found; its design is what failed
    } catch (const Error& error) {
      if (firstRefusal.empty()) firstRefusal = error.what();
    }
  }
  throw Error(fmt::format("implant: no defect it saw could be designed for (the likeliest: {}); it saw: {}; give the defect centre "
                          "with --defect-center X,Y,Z",
                          firstRefusal, describeCandidates(candidates)));
}

namespace {

ImplantDesign designAt(const SurfaceIndex& skullIndex, ImplantDesign design, const Eigen::Vector3d& hint, const ImplantDesignOptions& options) {
  const TriMesh& skull = skullIndex.mesh();
  const LocatedDefect located = options.located ? *options.located : locateDefect(skullIndex, hint, options);
  design.patch = located.patch;
  design.defectRadius = located.radius;
  design.borderGuide = located.guide;
  const DefectRegion region{design.patch.centre, design.defectRadius + 2.0, options.referenceRingWidth};

  // The reference.
  ReferenceMethod method = options.referenceMethod;
  if (method == ReferenceMethod::Automatic) {
    const double fromPlane = std::abs(design.symmetryPlane->signedDistance(design.patch.centre));
    if (fromPlane < design.defectRadius + options.midlineMargin) {
      method = ReferenceMethod::Sphere;
      design.referenceReason = fmt::format("the defect reaches within {:.0f} mm of the mid-sagittal plane (its centre is {:.1f} mm "
                                          "from it, its radius {:.1f} mm): mirroring has nothing to copy",
                                          options.midlineMargin, fromPlane, design.defectRadius);
    } else {
      method = ReferenceMethod::Mirror;
      design.referenceReason = fmt::format("one-sided defect: its border stays {:.1f} mm clear of the mid-sagittal plane",
                                          fromPlane - design.defectRadius);
    }
  } else {
    design.referenceReason = "chosen by the user";
  }
  design.referenceMethod = method;
  switch (method) {
    case ReferenceMethod::Mirror: {
      const MirroredReference mirrored = mirroredReference(skull, *design.symmetryPlane, region);
      design.referenceMesh = mirrored.mesh;
      design.referenceFitRms = mirrored.rmsOnRing;
      break;
    }
    case ReferenceMethod::Sphere: {
      const SphereReference sphere =
          options.bendSphereToRing ? bentSphereReference(skullIndex, design.patch, region) : sphereReference(skullIndex, region);
      design.referenceMesh = sphere.mesh;
      design.referenceFitRms = sphere.sphere.rmsResidual;
      if (options.bendSphereToRing) design.referenceBendAtCentre = sphere.bendAtCentre;
      break;
    }
    case ReferenceMethod::Mesh:
      if (!options.referenceMesh || options.referenceMesh->empty()) throw Error("implant: the template method is 'mesh' but no template mesh was given");
      design.referenceMesh = *options.referenceMesh;
      break;
    case ReferenceMethod::Automatic: break;
  }
  const SurfaceIndex referenceIndex(design.referenceMesh);

  // Markers: proposed, or the user's, checked against their surfaces.
  auto buildFromMarkers = [&] {
    design.smoothedMarkers = smoothMarkers(design.markers, design.patch.axis, options.smoothing);
    keepInsideOutOfBone(design.smoothedMarkers, skullIndex, design.patch, options.proposal.minimumThickness, options.proposal.clearance);
    design.solid = buildImplantSolid(design.markers, design.smoothedMarkers, design.patch, options.solid);
  };
  if (options.markers) {
    checkMarkersOnSurfaces(*options.markers, skullIndex, referenceIndex, options.proposal.tableTolerance);
    design.markers = *options.markers;
    design.insidePlacement = "the user's markers";
    buildFromMarkers();
  } else {
    MarkerProposalOptions proposal = options.proposal;
    proposal.proposeInside = !options.solid.thickness;
    const SurfaceIndex guideIndex(located.guide);
    auto propose = [&] {
      const MarkerProposal proposed = proposeMarkers(skullIndex, referenceIndex, design.patch, proposal, &guideIndex);
      design.markers = proposed.markers;
      design.medianBoneThickness = proposed.medianBoneThickness;
      design.openBorderFraction = proposed.openBorderFraction;
      design.insideFollowsWall = proposal.insideFollowsWall && proposal.proposeInside;
    };
    propose();
    try {
      buildFromMarkers();
      design.insidePlacement = design.insideFollowsWall ? "along the defect's wall to the inner table's rim" : "under the outside's border";
    } catch (const FoldedSolidError& folded) {
      if (!design.insideFollowsWall) throw;
      // The wall's rims fold the solid (a wall that overhangs the defect steeply, a ragged rim):
      // the inside's border goes under the outside's, which cannot fold, and the report says so.
      proposal.insideFollowsWall = false;
      propose();
      buildFromMarkers();
      design.insidePlacement = fmt::format("under the outside's border: along the wall {}", folded.what());
    }
  }
  measureConfidence(design, skullIndex);

  // How well the implant's outer border meets the skull: points every 0.5 mm along it.
  std::vector<Eigen::Vector3d> loop;  // the outside edge markers, in border order
  for (const ImplantMarker& marker : design.smoothedMarkers)
    if (marker.kind == MarkerKind::Edge && marker.side == MarkerSide::Outside) loop.push_back(marker.position);
  double sum = 0.0;
  int count = 0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Eigen::Vector3d a = loop[k], b = loop[(k + 1) % loop.size()];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.5)));
    for (int s = 0; s < steps; ++s) {
      const double d = skullIndex.closestPoint(a + (b - a) * (static_cast<double>(s) / steps))->distance;
      sum += d;
      ++count;
      design.borderDistanceMax = std::max(design.borderDistanceMax, d);
    }
  }
  design.borderDistanceMean = count > 0 ? sum / count : 0.0;
  return design;
}

}  // namespace

}  // namespace calvaria
