// The offscreen renderer on Mesa's lavapipe with the validation layer on: golden images of each
// feature at 320x240, plus checks of what the pictures must show that do not depend on the goldens
// (which side a view looks at, that the inside of a shell is tinted, that a see-through skull shows
// what is inside it). Any validation error fails the test.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <glm/gtc/matrix_transform.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <imgui.h>

#include "calvaria/scene/camera.hpp"
#include "calvaria/interaction/render_interop.hpp"
#include "calvaria/interaction/slice_scene.hpp"
#include "calvaria/planning/volume/volume_slice.hpp"
#include "calvaria/planning/mesh/primitive_meshes.hpp"
#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/offscreen_renderer.hpp"
#include "calvaria/renderer/render_error.hpp"
#include "golden_image.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria::render {
namespace {

constexpr int kWidth = 320, kHeight = 240;

class OffscreenRendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    GpuContextOptions options;
    options.validation = true;
    options.deviceNameContains = "llvmpipe";  // the goldens are lavapipe's
    context_ = new GpuContext(options);
    renderer_ = new OffscreenRenderer(*context_);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete context_;
  }
  void SetUp() override { ASSERT_TRUE(context_->validationEnabled()) << "the validation layer must watch every render test"; }
  void TearDown() override {
    for (const std::string& error : context_->validationErrors()) ADD_FAILURE() << "validation: " << error;
  }

  static std::string driver() {
    VkPhysicalDeviceVulkan12Properties driverProperties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_PROPERTIES};
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driverProperties, {}};
    vkGetPhysicalDeviceProperties2(context_->physicalDevice(), &properties);
    return std::string(properties.properties.deviceName) + " / " + driverProperties.driverInfo;
  }
  static void expectGolden(const RgbaImage& image, const std::string& name) {
    const testing::GoldenComparison comparison = testing::compareWithGolden(image, name, driver());
    EXPECT_TRUE(comparison.matches) << comparison.message;
  }
  static CameraView fitted(const Scene& scene, AnatomicalView view) {
    OrbitCamera camera;
    camera.setView(view);
    camera.fitTo(sceneBounds(scene));
    return camera.cameraView(float(kWidth) / float(kHeight));
  }

  static GpuContext* context_;
  static OffscreenRenderer* renderer_;
};
GpuContext* OffscreenRendererTest::context_ = nullptr;
OffscreenRenderer* OffscreenRendererTest::renderer_ = nullptr;

SceneMesh sceneMesh(const TriMesh& mesh, const glm::vec3& colour, float opacity = 1.0f) {
  SceneMesh object;
  object.mesh = interaction::meshData(mesh);
  object.colour = colour;
  object.opacity = opacity;
  return object;
}

// Where the pixels of a colour family lie: their count and mean column.
struct Blob {
  int count = 0;
  double meanX = 0.0;
};
template <class Predicate>
Blob pixelsWhere(const RgbaImage& image, Predicate predicate) {
  Blob blob;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (predicate(image.at(x, y))) ++blob.count, blob.meanX += x;
  if (blob.count) blob.meanX /= blob.count;
  return blob;
}
bool reddish(const std::uint8_t* p) { return p[0] > 120 && p[1] < 80 && p[2] < 80; }
bool greenish(const std::uint8_t* p) { return p[1] > 120 && p[0] < 80 && p[2] < 80; }
bool bluish(const std::uint8_t* p) { return p[2] > 110 && p[0] < 90 && p[1] < 110; }

TEST_F(OffscreenRendererTest, AnatomicalViewsLookAtTheNamedSide) {
  // A red ball on the patient's left (+x in LPS), a green one in front (-y), around a bone ball.
  Scene scene;
  scene.meshes.push_back(sceneMesh(sphereMesh(Eigen::Vector3d::Zero(), 40.0, 32, 64), {0.89f, 0.85f, 0.76f}));
  scene.meshes.push_back(sceneMesh(sphereMesh(Eigen::Vector3d(60.0, 0.0, 0.0), 15.0, 16, 32), {0.9f, 0.05f, 0.05f}));
  scene.meshes.push_back(sceneMesh(sphereMesh(Eigen::Vector3d(0.0, -60.0, 0.0), 15.0, 16, 32), {0.05f, 0.9f, 0.05f}));

  // From the front the patient's left is on the viewer's right; the front ball covers the centre.
  const RgbaImage anterior = renderer_->render(scene, fitted(scene, AnatomicalView::Anterior), kWidth, kHeight);
  expectGolden(anterior, "views_anterior");
  EXPECT_GT(pixelsWhere(anterior, reddish).meanX, pixelsWhere(anterior, greenish).meanX + 40.0);
  // From the left the front (anterior) is on the viewer's left.
  const RgbaImage left = renderer_->render(scene, fitted(scene, AnatomicalView::Left), kWidth, kHeight);
  expectGolden(left, "views_left");
  EXPECT_LT(pixelsWhere(left, greenish).meanX, pixelsWhere(left, reddish).meanX - 40.0);
  // From above, with the face up (a bird's-eye view over the head), the patient's left is on the
  // viewer's left.
  const RgbaImage superior = renderer_->render(scene, fitted(scene, AnatomicalView::Superior), kWidth, kHeight);
  EXPECT_LT(pixelsWhere(superior, reddish).meanX, pixelsWhere(superior, greenish).meanX - 40.0);
}

TEST_F(OffscreenRendererTest, InsideOfACutOpenShellIsTinted) {
  // A spherical shell (outer 50 mm, inner 44 mm) beside a one-layer sphere (a surface scan), both
  // with their top cut away, seen from above and in front: inside the scan and in the shell's cut
  // the back faces show.
  TriMesh shell = testing::sphericalShell(50.0, 44.0, 48, 96);
  appendMesh(shell, sphereMesh(Eigen::Vector3d(120.0, 0.0, 0.0), 50.0, 48, 96));
  std::vector<int> top;
  for (Eigen::Index f = 0; f < shell.F.rows(); ++f)
    if (faceCentroid(shell, f).z() > 20.0) top.push_back(static_cast<int>(f));
  TriMesh open;
  open.V = shell.V;
  open.F.resize(shell.F.rows() - static_cast<Eigen::Index>(top.size()), 3);
  for (Eigen::Index f = 0, k = 0, t = 0; f < shell.F.rows(); ++f) {
    if (t < static_cast<Eigen::Index>(top.size()) && top[static_cast<std::size_t>(t)] == f) {
      ++t;
      continue;
    }
    open.F.row(k++) = shell.F.row(f);
  }
  Scene scene;
  scene.meshes.push_back(sceneMesh(open, {0.89f, 0.85f, 0.76f}));
  OrbitCamera camera;
  camera.setView(AnatomicalView::Superior);
  camera.fitTo(sceneBounds(scene));
  camera.orbit(0.0f, glm::radians(30.0f));  // tip the camera toward the front
  const RgbaImage image = renderer_->render(scene, camera.cameraView(float(kWidth) / kHeight), kWidth, kHeight);
  expectGolden(image, "shell_inside");
  // The back faces inside (reddish brown) and the bone outside (ivory) both show.
  const Blob inside = pixelsWhere(image, [](const std::uint8_t* p) { return p[0] > p[1] + 40 && p[0] > p[2] + 40; });
  const Blob outside = pixelsWhere(image, [](const std::uint8_t* p) { return p[0] > 120 && p[1] > 110 && p[2] > 80 && p[0] - p[1] < 30; });
  EXPECT_GT(inside.count, kWidth * kHeight / 50);
  EXPECT_GT(outside.count, kWidth * kHeight / 20);
}

TEST_F(OffscreenRendererTest, SeeThroughSkullShowsWhatIsInside) {
  // A blue implant-sized ball inside a bone ball drawn at 35 % opacity.
  Scene scene;
  scene.meshes.push_back(sceneMesh(sphereMesh(Eigen::Vector3d::Zero(), 50.0, 32, 64), {0.89f, 0.85f, 0.76f}, 0.35f));
  scene.meshes.push_back(sceneMesh(sphereMesh(Eigen::Vector3d::Zero(), 20.0, 16, 32), {0.1f, 0.25f, 0.9f}));
  const RgbaImage image = renderer_->render(scene, fitted(scene, AnatomicalView::Anterior), kWidth, kHeight);
  expectGolden(image, "see_through");
  const std::uint8_t* centre = image.at(kWidth / 2, kHeight / 2);
  EXPECT_GT(centre[2], centre[0]) << "the inner ball shows through at the centre";
  // Opaque, the same bone ball hides it.
  scene.meshes[0].opacity = 1.0f;
  const RgbaImage opaque = renderer_->render(scene, fitted(scene, AnatomicalView::Anterior), kWidth, kHeight);
  EXPECT_EQ(pixelsWhere(opaque, bluish).count, 0);
}

TEST_F(OffscreenRendererTest, StereoDrawsBothEyesInOnePassAsTwoMonoRendersWould) {
  Scene scene;
  scene.meshes.push_back(sceneMesh(testing::eggSkull(), {0.89f, 0.85f, 0.76f}));
  scene.labels.push_back({glm::vec3(0.0f, -85.0f, 0.0f), "42.0 mm"});  // each eye places it
  OrbitCamera camera;
  camera.setView(AnatomicalView::Anterior);
  camera.fitTo(sceneBounds(scene));
  const CameraView centre = camera.cameraView(float(kWidth) / kHeight);
  // Eyes 64 mm apart: each view is the centre view shifted by half of that.
  std::array<CameraView, 2> eyes{centre, centre};
  eyes[0].view = glm::translate(glm::mat4(1.0f), glm::vec3(32.0f, 0.0f, 0.0f)) * centre.view;
  eyes[1].view = glm::translate(glm::mat4(1.0f), glm::vec3(-32.0f, 0.0f, 0.0f)) * centre.view;
  const std::array<RgbaImage, 2> stereo = renderer_->renderStereo(scene, eyes, kWidth, kHeight);
  expectGolden(stereo[0], "stereo_left");
  EXPECT_NE(stereo[0].pixels, stereo[1].pixels);
  // The label's white letters in both eyes, not only the first.
  for (int eye = 0; eye < 2; ++eye)
    EXPECT_GT(pixelsWhere(stereo[eye], [](const std::uint8_t* p) { return p[0] > 235 && p[1] > 235 && p[2] > 235; }).count, 40) << "eye " << eye;
  for (int eye = 0; eye < 2; ++eye)
    EXPECT_EQ(stereo[eye].pixels, renderer_->render(scene, eyes[eye], kWidth, kHeight).pixels) << "eye " << eye;
}

TEST_F(OffscreenRendererTest, ChangedMeshesAreUploadedAgainAndRemovedOnesDropped) {
  Scene scene;
  auto ball = interaction::meshData(sphereMesh(Eigen::Vector3d::Zero(), 30.0, 16, 32));
  scene.meshes.push_back({"ball", ball});
  scene.meshes.push_back({"box", interaction::meshData(testing::cube(40.0))});
  scene.meshes[1].transform = glm::translate(glm::mat4(1.0f), glm::vec3(60.0f, 0.0f, 0.0f));
  const CameraView view = fitted(scene, AnatomicalView::Anterior);
  const RgbaImage before = renderer_->render(scene, view, kWidth, kHeight);
  EXPECT_EQ(renderer_->monoPass().meshesOnGpu(), 2u);

  // The same MeshData edited in place with a new revision: uploaded again, the picture follows.
  for (glm::vec3& p : ball->positions) p *= 1.3f;
  ball->revision = 1;
  const RgbaImage after = renderer_->render(scene, view, kWidth, kHeight);
  EXPECT_NE(before.pixels, after.pixels);
  EXPECT_EQ(renderer_->monoPass().meshesOnGpu(), 2u);
  // A different MeshData in its place: the old one leaves the GPU.
  scene.meshes[0].mesh = interaction::meshData(sphereMesh(Eigen::Vector3d::Zero(), 30.0, 16, 32));
  EXPECT_EQ(renderer_->render(scene, view, kWidth, kHeight).pixels, before.pixels);
  EXPECT_EQ(renderer_->monoPass().meshesOnGpu(), 2u);

  // Hidden meshes are not drawn; removed ones leave the GPU.
  scene.meshes[1].visible = false;
  const RgbaImage hidden = renderer_->render(scene, view, kWidth, kHeight);
  EXPECT_NE(hidden.pixels, after.pixels);
  scene.meshes.pop_back();
  renderer_->render(scene, view, kWidth, kHeight);
  EXPECT_EQ(renderer_->monoPass().meshesOnGpu(), 1u);
}

TEST_F(OffscreenRendererTest, ColourMapsShowScalarsWithTheirLegend) {
  // A ball whose scalar is its height: -10 at the bottom to +10 at the top, in the diverging map.
  auto ball = interaction::meshData(sphereMesh(Eigen::Vector3d::Zero(), 40.0, 32, 64));
  for (const glm::vec3& p : ball->positions) ball->scalars.push_back(p.z / 4.0f);
  Scene scene;
  scene.meshes.push_back({"ball", ball});
  scene.meshes[0].colouring = ScalarColouring{ColourMap::Diverging, -10.0f, 10.0f};
  scene.legend = Legend{*scene.meshes[0].colouring, "mm"};
  const RgbaImage image = renderer_->render(scene, fitted(scene, AnatomicalView::Anterior), kWidth, kHeight);
  expectGolden(image, "colour_map_diverging");
  // Red above, blue below, on the ball (centre column) and on the legend bar (right edge).
  for (const int x : {kWidth / 2 - 30, kWidth - 35}) {
    const std::uint8_t* top = image.at(x, kHeight / 2 - 40);
    const std::uint8_t* bottom = image.at(x, kHeight / 2 + 40);
    EXPECT_GT(top[0], top[2] + 40) << "x " << x;
    EXPECT_GT(bottom[2], bottom[0] + 40) << "x " << x;
  }
  scene.meshes[0].colouring = ScalarColouring{ColourMap::Viridis, -10.0f, 10.0f};
  scene.legend = Legend{*scene.meshes[0].colouring, "thickness (mm)"};
  expectGolden(renderer_->render(scene, fitted(scene, AnatomicalView::Anterior), kWidth, kHeight), "colour_map_viridis");
}

TEST_F(OffscreenRendererTest, OverlaysDrawMarkersPlanesWithTheirCurvesLinesPointsLabelsAndTheGizmo) {
  Scene scene;
  scene.meshes.push_back(sceneMesh(testing::eggSkull(), {0.89f, 0.85f, 0.76f}));
  scene.meshes[0].highlight = Highlight::Selected;
  // The four marker kinds' colours, on the front of the egg.
  const glm::vec3 kinds[4] = {{1.0f, 0.2f, 0.2f}, {1.0f, 0.8f, 0.1f}, {0.2f, 0.6f, 1.0f}, {0.2f, 0.9f, 0.4f}};
  for (int k = 0; k < 4; ++k) scene.markers.push_back({glm::vec3(-36.0f + 24.0f * k, -84.0f, 15.0f), kinds[k], 7.0f});
  // The mid-sagittal cutting plane and where it cuts the bone (both surfaces of the shell).
  scene.planes.push_back({glm::vec3(0.0f), glm::vec3(1.0f, 0.0f, 0.0f), 170.0f});
  for (Polyline& curve : interaction::sectionPolylines(planeSection(testing::eggSkull(), Plane{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()}),
                                          {0.3f, 1.0f, 1.0f}))
    scene.polylines.push_back(std::move(curve));
  scene.polylines.push_back({{{-60.0f, -70.0f, -30.0f}, {0.0f, -85.0f, -30.0f}, {60.0f, -70.0f, -30.0f}}, false, {1.0f, 0.85f, 0.2f}, 3.0f});
  scene.points.push_back({{{-40.0f, -80.0f, -50.0f}, {40.0f, -80.0f, -50.0f}}, {1.0f, 1.0f, 1.0f}, 7.0f});
  scene.labels.push_back({glm::vec3(0.0f, -85.0f, -30.0f), "42.0 mm"});
  scene.labels.push_back({glm::vec3(0.0f, -2000.0f, 0.0f), "behind the eye"});  // left out: the golden has one label
  scene.gizmo = Gizmo{glm::vec3(0.0f, -90.0f, 40.0f), glm::mat3(1.0f), 30.0f, true, 2, 0b111u};
  // From the front and a little to the patient's right and above, so that the plane shows as a square.
  OrbitCamera camera;
  camera.setView(AnatomicalView::Anterior);
  camera.fitTo(sceneBounds(scene));
  camera.orbit(glm::radians(-35.0f), glm::radians(20.0f));
  const RgbaImage image = renderer_->render(scene, camera.cameraView(float(kWidth) / kHeight), kWidth, kHeight);
  expectGolden(image, "overlays");
  // The blue and the green marker are seen (red and yellow share their colours with the gizmo).
  EXPECT_GT(pixelsWhere(image, [](const std::uint8_t* p) { return p[2] > 150 && p[2] > p[0] + 60; }).count, 15);
  EXPECT_GT(pixelsWhere(image, [](const std::uint8_t* p) { return p[1] > 150 && p[1] > p[0] + 60 && p[1] > p[2] + 40; }).count, 15);
}

TEST_F(OffscreenRendererTest, SectionViewCutsAndCapsClosedSolids) {
  // The egg skull (a closed shell of 7 mm bone) cut by the mid-sagittal plane, seen from the left:
  // the cut face of the bone shows in the cap colour; inside it the far half's inner table.
  Scene scene;
  scene.meshes.push_back(sceneMesh(testing::eggSkull(), {0.89f, 0.85f, 0.76f}));
  scene.meshes[0].closed = true;
  scene.section = SectionPlane{glm::vec3(0.0f), glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.8f, 0.1f, 0.1f)};
  const RgbaImage image = renderer_->render(scene, fitted(scene, AnatomicalView::Left), kWidth, kHeight);
  expectGolden(image, "section_capped");
  // The cap is a ring: red at the rim of the egg's outline, bone (the far inner table) at its centre.
  const auto capColoured = [](const std::uint8_t* p) { return p[0] > 150 && p[0] > p[1] + 80 && p[0] > p[2] + 80; };
  EXPECT_GT(pixelsWhere(image, capColoured).count, 500);
  EXPECT_FALSE(capColoured(image.at(kWidth / 2, kHeight / 2)));
  // Without the section the same view shows the outside of the shell only.
  scene.section.reset();
  EXPECT_EQ(pixelsWhere(renderer_->render(scene, fitted(scene, AnatomicalView::Left), kWidth, kHeight), capColoured).count, 0);
}

TEST_F(OffscreenRendererTest, ImGuiPanelsAreDrawnOverTheScene) {
  // An ImGui context of its own, the size of the picture, with no settings file.
  ImGuiContext* ui = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(float(kWidth), float(kHeight));
  io.DeltaTime = 1.0f / 60.0f;
  io.Fonts->Build();  // the font atlas the ImGui pass uploads
  Scene scene;
  scene.meshes.push_back(sceneMesh(sphereMesh(Eigen::Vector3d::Zero(), 40.0, 32, 64), {0.89f, 0.85f, 0.76f}));
  bool visible = true;
  float opacity = 0.6f;
  const auto frame = [&] {
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(8, 8));
    ImGui::SetNextWindowSize(ImVec2(190, 90));
    ImGui::Begin("Objects");
    ImGui::Checkbox("skull", &visible);
    ImGui::SliderFloat("opacity", &opacity, 0.0f, 1.0f);
    ImGui::Text("implant 12.3 cm3");
    ImGui::End();
    ImGui::Render();
    return renderer_->render(scene, fitted(scene, AnatomicalView::Anterior), kWidth, kHeight, ImGui::GetDrawData());
  };
  frame();  // ImGui lays a window out on its first frame and draws it from the second
  const RgbaImage image = frame();
  ImGui::DestroyContext(ui);
  expectGolden(image, "imgui_panel");
  // The panel covers the top-left corner (ImGui's dark window background, not the scene's grey) and
  // its text is light; the ball still shows beside it.
  const std::uint8_t* panel = image.at(150, 70);
  const std::uint8_t* background = image.at(300, 230);
  EXPECT_NE(panel[0], background[0]);
  EXPECT_GT(pixelsWhere(image, [](const std::uint8_t* p) { return p[0] > 200 && p[1] > 200 && p[2] > 200; }).count, 50);
  EXPECT_GT(image.at(kWidth / 2 + 40, kHeight / 2)[0], 150) << "the ball beside the panel";
}

TEST_F(OffscreenRendererTest, ImageSizeOutOfRangeIsAClearError) {
  Scene scene;
  EXPECT_THROW(renderer_->render(scene, CameraView{}, 0, 10), RenderError);
}


// A ball of bone (1000 HU, radius 30 mm, at `kBall`) in air (-1000 HU), 64 voxels of 2 mm on an
// oblique grid whose middle is the world's origin, with a 2 mm ramp at the ball's border.
const Eigen::Vector3d kBall(10.0, -5.0, 0.0);
Volume ballCt() {
  Volume ct;
  ct.size = {64, 64, 64};
  ct.spacing = Eigen::Vector3d(2.0, 2.0, 2.0);
  ct.direction = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  ct.origin = -ct.direction * Eigen::Vector3d(63.0, 63.0, 63.0);  // the grid's middle at the world's origin
  ct.type = ScalarType::Int16;
  ct.units = VoxelUnits::Hounsfield;
  ct.data.resize(ct.voxelCount() * 2);
  for (int k = 0; k < 64; ++k)
    for (int j = 0; j < 64; ++j)
      for (int i = 0; i < 64; ++i) {
        const double r = (ct.position(Eigen::Vector3d(i, j, k)) - kBall).norm();
        const auto hu = static_cast<std::int16_t>(std::clamp(1000.0 - 1000.0 * (r - 30.0), -1000.0, 1000.0));  // 2 mm ramp
        std::memcpy(ct.data.data() + 2 * ct.index(i, j, k), &hu, 2);
      }
  return ct;
}

// A ball of bone (1000 HU) in air (-1000 HU), 64 voxels of 2 mm on an oblique grid, and the sphere
// mesh of its surface: the GPU's slice must show the CT where the CPU's reference sampling does, with
// the mesh's section curve on the ball's border.
TEST_F(OffscreenRendererTest, CtSliceSamplesTheVolumeWhereItLiesWithTheSectionCurveOnIt) {
  const Volume ct = ballCt();
  const Eigen::Vector3d ball = kBall;
  Scene meshes;
  meshes.meshes.push_back(sceneMesh(sphereMesh(ball, 30.0, 48, 96), {0.89f, 0.85f, 0.76f}));
  const SlicePlane plane = middleSlice(ct, SliceAxis::Axial);
  Scene scene;
  scene.background = glm::vec3(0.0f);
  scene.volume = interaction::volumeImage(ct);
  scene.slices.push_back(interaction::sceneSlice(plane, boneWindow()));
  scene.polylines = interaction::sliceSectionCurves(meshes, plane);
  ASSERT_EQ(scene.polylines.size(), 1u);
  const RgbaImage image = renderer_->render(scene, interaction::sliceCamera(plane, float(kWidth) / float(kHeight)), kWidth, kHeight);
  expectGolden(image, "ct_slice");

  // The picture's pixel (x, y) shows the plane's point at mm (x, y) from the centre: the camera fits
  // the plane's height to the picture's.
  const double mmPerPixel = 2.0 * plane.halfHeightMm / kHeight;
  const auto pictureOf = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - plane.centre;
    return std::pair<int, int>(int(std::lround(kWidth / 2.0 + d.dot(plane.right) / mmPerPixel - 0.5)),
                               int(std::lround(kHeight / 2.0 + d.dot(plane.down) / mmPerPixel - 0.5)));
  };
  // Inside the ball: grey as the bone window gives 1000 HU (0.75); in air inside the volume: black.
  const auto [cx, cy] = pictureOf(ball);
  EXPECT_NEAR(image.at(cx, cy)[0], 0.75 * 255, 3.0);
  const auto [ax, ay] = pictureOf(ball + Eigen::Vector3d(-45, 0, 0));
  EXPECT_LE(image.at(ax, ay)[0], 2);
  // Against the CPU's trilinear reference, on a ring crossing the ramp (away from the yellow curve).
  int compared = 0;
  for (int angle = 0; angle < 360; angle += 15) {
    const double t = angle * M_PI / 180.0;
    const Eigen::Vector3d p = ball + 27.0 * (std::cos(t) * plane.right + std::sin(t) * plane.down);
    const auto [x, y] = pictureOf(p);
    const auto expected = sampleVolume(ct, plane.point((x + 0.5 - kWidth / 2.0) * mmPerPixel, (y + 0.5 - kHeight / 2.0) * mmPerPixel));
    ASSERT_TRUE(expected.has_value());
    EXPECT_NEAR(image.at(x, y)[1], boneWindow().grey(*expected) * 255.0, 4.0) << angle;
    ++compared;
  }
  EXPECT_EQ(compared, 24);
  // The section curve: yellow where the ball's border is, 30 mm from its centre, on the picture's right.
  const auto [ex, ey] = pictureOf(ball + 30.0 * plane.right);
  bool yellow = false;
  for (int dx = -2; dx <= 2; ++dx) {
    const std::uint8_t* p = image.at(ex + dx, ey);
    yellow = yellow || (p[0] > 200 && p[1] > 170 && p[2] < 90);
  }
  EXPECT_TRUE(yellow);

  // The bone threshold previewed: inside the ball (above 300 HU) tinted orange, the air left grey.
  scene.slices.front() = interaction::sceneSlice(plane, boneWindow(), 300.0);
  scene.polylines.clear();
  const RgbaImage preview = renderer_->render(scene, interaction::sliceCamera(plane, float(kWidth) / float(kHeight)), kWidth, kHeight);
  const std::uint8_t* inside = preview.at(cx, cy);
  EXPECT_GT(inside[0], inside[1] + 40);
  EXPECT_GT(inside[1], inside[2] + 20);
  EXPECT_EQ(preview.at(ax, ay)[0], image.at(ax, ay)[0]);
}


// A 2D slice view: the same slice drawn flat in a rectangle of the picture, over a mesh that fills
// the picture, must show the CT where the CPU's reference sampling does at every pixel of the
// rectangle, and leave every pixel outside it as the scene without the view.
TEST_F(OffscreenRendererTest, SliceViewOnScreenShowsTheVolumeInItsRectangleOverTheScene) {
  const Volume ct = ballCt();
  const SlicePlane plane = middleSlice(ct, SliceAxis::Axial);  // the ball off the middle both ways: a flip would show
  Scene scene;
  scene.meshes.push_back(sceneMesh(sphereMesh(Eigen::Vector3d::Zero(), 40.0, 32, 64), {0.2f, 0.6f, 0.9f}));
  const CameraView camera = interaction::sliceCamera(plane, float(kWidth) / float(kHeight));
  const RgbaImage without = renderer_->render(scene, camera, kWidth, kHeight);
  // The view's rectangle: 150 pixels wide at (100, 50), in the plane's proportions.
  const float wide = 150.0f, high = wide * float(plane.halfHeightMm / plane.halfWidthMm);
  const glm::vec4 rectangle(100.0f, 50.0f, 100.0f + wide, 50.0f + high);
  scene.volume = interaction::volumeImage(ct);
  render::VolumeSlice view = interaction::sceneSlice(plane, boneWindow());
  view.onScreen = rectangle;
  scene.slices.push_back(view);
  const RgbaImage with = renderer_->render(scene, camera, kWidth, kHeight);
  int inside = 0, matched = 0, outsideChanged = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const bool in = x >= 101 && x + 1 < int(rectangle.z) && y >= 51 && y + 1 < int(rectangle.w);  // a pixel's margin at the edges
      const bool out = x < 99 || x > int(rectangle.z) + 1 || y < 49 || y > int(rectangle.w) + 1;
      if (out) outsideChanged += std::memcmp(with.at(x, y), without.at(x, y), 4) != 0;
      if (!in) continue;
      const Eigen::Vector3d point = interaction::pointOfPixel(plane, rectangle, glm::vec2(x + 0.5f, y + 0.5f));
      const std::optional<double> value = sampleVolume(ct, point);
      const double expected = value ? boneWindow().grey(*value) * 255.0 : 0.0;
      // The ramp is 2 mm wide: a value off by the GPU's half floats and filtering, or a neighbour's.
      matched += std::abs(double(with.at(x, y)[1]) - expected) <= 6.0;
      ++inside;
    }
  EXPECT_EQ(outsideChanged, 0);
  EXPECT_GT(inside, 10000);
  EXPECT_GE(matched, inside * 99 / 100) << matched << " of " << inside;
  // Where the picture's middle is the ball: bone grey (0.75), not the mesh's blue.
  const glm::vec2 ballPixel = interaction::pixelOfPoint(plane, rectangle, kBall - (kBall - plane.centre).dot(plane.normal()) * plane.normal());
  const std::uint8_t* centre = with.at(int(ballPixel.x), int(ballPixel.y));
  EXPECT_NEAR(centre[0], 0.75 * 255, 3.0);
  EXPECT_NEAR(centre[2], 0.75 * 255, 3.0);
}

}  // namespace
}  // namespace calvaria::render
