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
    radius = border.radiusMax();
    centre = patch.lift(border.centroid(), 0.0);
    if (border.centroid().norm() < 0.5) break;
  }
  return located;
}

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

  Eigen::Vector3d hint;
  if (options.located) {
    hint = options.located->patch.centre;
  } else if (options.defectCentre) {
    hint = *options.defectCentre;
    if (!hint.allFinite()) throw Error("implant: the defect centre must be three finite numbers");
    if (!skullIndex.closestPoint(hint, 60.0))
      throw Error(fmt::format("implant: the defect centre ({:.1f}, {:.1f}, {:.1f}) is more than 60 mm from the skull", hint.x(),
                              hint.y(), hint.z()));
  } else {
    design.found = findDefect(skullIndex, *design.symmetryPlane, options.search);
    hint = design.found->centre;
  }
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
  if (options.markers) {
    checkMarkersOnSurfaces(*options.markers, skullIndex, referenceIndex, options.proposal.tableTolerance);
    design.markers = *options.markers;
  } else {
    MarkerProposalOptions proposal = options.proposal;
    proposal.proposeInside = !options.solid.thickness;
    const SurfaceIndex guideIndex(located.guide);
    const MarkerProposal proposed = proposeMarkers(skullIndex, referenceIndex, design.patch, proposal, &guideIndex);
    design.markers = proposed.markers;
    design.medianBoneThickness = proposed.medianBoneThickness;
  }
  design.smoothedMarkers = smoothMarkers(design.markers, design.patch.axis, options.smoothing);
  keepInsideOutOfBone(design.smoothedMarkers, skullIndex, design.patch, options.proposal.minimumThickness, options.proposal.clearance);
  design.solid = buildImplantSolid(design.markers, design.smoothedMarkers, design.patch, options.solid);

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

}  // namespace calvaria
