#pragma once
// The plain data the renderer draws: meshes with their transforms and materials, and the cameras.
// It knows nothing of surgery; the planning side (a plan, a design) is turned into a Scene elsewhere.
// Units are millimetres in patient LPS coordinates, as everywhere in Calvaria.

#include <cstdint>
#include <glm/glm.hpp>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace calvaria::render {

// Triangles with one normal per vertex; `indices` holds three per triangle, counter-clockwise seen
// from outside. Shared between scenes by pointer: the renderer uploads a MeshData once and again only
// when a different one (or one with a new `revision`) appears in the scene.
struct MeshData {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;
  std::vector<float> scalars;  // empty, or one per vertex (a deviation in mm, a thickness) for a colour map
  std::uint64_t revision = 0;
};

// Scalars shown as colours: viridis for magnitudes, the diverging blue-white-red map for signed
// deviations (blue below zero, red above; give it a range symmetric about zero).
enum class ColourMap { Viridis, Diverging };
struct ScalarColouring {
  ColourMap map = ColourMap::Viridis;
  float min = 0.0f, max = 1.0f;  // the ends of the map; values beyond take the end colours
};

enum class Highlight { None, Hovered, Selected };

struct SceneMesh {
  std::string name;
  std::shared_ptr<const MeshData> mesh;
  glm::mat4 transform{1.0f};                    // object to world (a rigid motion)
  glm::vec3 colour{0.89f, 0.85f, 0.76f};        // linear RGB of the outside; bone by default
  glm::vec3 backColour{0.55f, 0.23f, 0.20f};    // the inside of a shell seen through a cut or a hole
  float opacity = 1.0f;                         // below 1 the mesh is drawn see-through
  bool visible = true;
  bool closed = false;                          // a closed solid: capped where the section plane cuts it
  std::optional<ScalarColouring> colouring;     // colour by the mesh's scalars instead of `colour`
  Highlight highlight = Highlight::None;
};

// A polyline drawn `width` pixels wide whatever the zoom: a curve on the bone, a template strip, the
// outline of a plane. `onTop` draws it over the meshes instead of hidden by them.
struct Polyline {
  std::vector<glm::vec3> points;
  bool closed = false;
  glm::vec3 colour{1.0f, 0.85f, 0.2f};
  float width = 2.0f;
  bool onTop = false;
};

// Points drawn as squares of `size` pixels.
struct PointSet {
  std::vector<glm::vec3> points;
  glm::vec3 colour{1.0f, 1.0f, 1.0f};
  float size = 5.0f;
  bool onTop = false;
};

// A marker: a small lit sphere of `radius` mm (instanced, so thousands cost little).
struct Marker {
  glm::vec3 position{0.0f};
  glm::vec3 colour{1.0f, 1.0f, 1.0f};
  float radius = 1.5f;
};

// A translucent square on a plane, `size` mm across, with a bright outline (a cutting plane).
struct PlaneOverlay {
  glm::vec3 centre{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  float size = 120.0f;
  glm::vec3 colour{0.3f, 0.75f, 1.0f};
  float opacity = 0.25f;
};

// Text at the picture position of a 3D point (a distance in mm beside its measurement line).
struct Label {
  glm::vec3 anchor{0.0f};
  std::string text;
  glm::vec3 colour{1.0f, 1.0f, 1.0f};
};

// The colour bar of a colour map, at the right edge, with its ends and middle written beside it.
struct Legend {
  ScalarColouring colouring;
  std::string title;  // e.g. "deviation (mm)"
};

// A CT (or a mask) as a 3D image for the slices to sample: its voxels as half floats (x fastest, in the
// volume's own units: HU for a CT), and where it lies. Shared by pointer and uploaded once, as meshes.
struct VolumeImage {
  int width = 0, height = 0, depth = 0;
  std::vector<std::uint16_t> halfValues;  // IEEE half floats, width × height × depth
  glm::mat4 textureFromWorld{1.0f};       // world mm to texture coordinates, 0..1 across the voxels' extent
  std::uint64_t revision = 0;
};

// One slice of the scene's volume drawn as an opaque rectangle in the world: the voxels under it in
// grey by a window (centre and width in the volume's units), black where it leaves the volume.
struct VolumeSlice {
  glm::vec3 centre{0.0f};
  glm::vec3 right{1.0f, 0.0f, 0.0f}, down{0.0f, 1.0f, 0.0f};  // unit directions of the picture's x and y
  float halfWidth = 100.0f, halfHeight = 100.0f;              // mm
  float windowCentre = 500.0f, windowWidth = 2000.0f;
  // The bone threshold previewed before meshing: voxels above it tinted orange. NaN: no preview.
  float threshold = std::numeric_limits<float>::quiet_NaN();
  // A 2D slice view: drawn flat in this rectangle of the picture (pixels from its top-left: x0, y0,
  // x1, y1) over the scene and under the panels, the slice's right and down along the picture's.
  std::optional<glm::vec4> onScreen;
};

// The 3-axis move/rotate handle: arrows along the axes (and rings about them when `rotate`, of
// radius kGizmoRingShare × size), the active axis drawn bright.
inline constexpr float kGizmoRingShare = 0.8f;
struct Gizmo {
  glm::vec3 origin{0.0f};
  glm::mat3 axes{1.0f};  // columns: the three directions, in world coordinates
  float size = 40.0f;    // mm, arrow length
  bool rotate = false;
  int activeAxis = -1;   // 0, 1, 2 or none
  unsigned ringMask = 0b111u;  // the axes whose rings are drawn (bit k: axis k)
};

// One clipping plane for looking into the skull: what lies on the side the normal points to is cut
// away, and closed meshes show their cut face in `capColour`.
struct SectionPlane {
  glm::vec3 point{0.0f};
  glm::vec3 normal{1.0f, 0.0f, 0.0f};
  glm::vec3 capColour{0.80f, 0.42f, 0.35f};
};

// What one eye (or the single desktop camera) sees: world to view, and view to Vulkan clip space
// (depth 0..1, y up as in OpenGL: the renderer flips the viewport).
struct CameraView {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
};

struct Scene {
  std::vector<SceneMesh> meshes;
  std::vector<Marker> markers;
  std::vector<PlaneOverlay> planes;
  std::vector<Polyline> polylines;
  std::vector<PointSet> points;
  std::vector<Label> labels;
  std::optional<Gizmo> gizmo;
  std::optional<Legend> legend;
  std::optional<SectionPlane> section;
  std::shared_ptr<const VolumeImage> volume;  // what `slices` sample; none: no slices are drawn
  std::vector<VolumeSlice> slices;
  // Where the frame's ImGui panels go when not over the picture: a panel in the world (the headset's
  // menu on the off hand), as the transform from its pixels (x right, y down) to world mm.
  std::optional<glm::mat4> panelInWorld;
  glm::vec3 background{0.16f, 0.18f, 0.21f};  // linear RGB
};

}  // namespace calvaria::render
