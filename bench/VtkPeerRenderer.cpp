#include "VtkPeerRenderer.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkFloatArray.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkShortArray.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <vector>

#include "reference/ClassificationLut.h"
#include "reference/SurfaceShading.h"

// What the peer cannot match, and why (the effect on the demo case is in bench/README.md):
// - Sampling: VTK samples points at entry + (jitter + k) * step, each worth a whole step, with
//   its own jitter texture; ours samples the midpoints of the pieces, the first and last pieces
//   shorter, and composites mesh fragments exactly at their depth. VTK's loop
//   tests for the exit after sampling, so it takes one whole step at or past the (clipped)
//   exit: rays that only graze a face of the volume get a step of edge voxels more than ours
//   (the one-pixel bands at the top and bottom of the demo volume). VTK stops a ray at
//   alpha > 1 - 1/255.
// - Meshes: dual depth peeling is exact only up to 2 x peels layers per pixel; VTK blends what
//   is left in one approximate pass. Its headlight shades with the view axis (n.z in view
//   space) where ours uses each pixel's own view ray, and its translucent colours are not
//   clamped per fragment. Depths are window z in a 24-bit buffer, not linear t.
// - The classification is resampled by VTK into its own float tables (a power of two of
//   entries over the table's range) and corrected for the step per table entry, not per sample.
// - Gradient shading of the volume uses VTK's own lighting model, not SurfaceShading.
// - ROI: a box (rotated or not) becomes six clipping planes; the ellipsoid is ignored (VTK has
//   no ellipsoidal clip for this mapper). VTK allows 8 clipping planes, so with a box ROI the
//   volume is bounded by its padded box (half a voxel of clamped values beyond ours).
// - No depth-complexity mode.

namespace diaphane::bench {
namespace {

using Clock = std::chrono::steady_clock;

template <class T>
using Ptr = vtkSmartPointer<T>;

// Our volume box is whole voxels (index -0.5 ... n - 0.5) with clamp-to-edge sampling, while a
// vtkImageData's box ends at the outer voxel centres. One voxel of replicated edge values on every
// side, cut back to our box by clipping planes, reproduces ours exactly.
Ptr<vtkImageData> paddedImage(const Volume& volume) {
  const glm::ivec3 n = volume.dimensions();
  const glm::ivec3 padded = n + 2;
  const glm::dmat4& m = volume.indexToPatient();
  const glm::dvec3 spacing = volume.spacing();
  auto image = Ptr<vtkImageData>::New();
  image->SetDimensions(padded.x, padded.y, padded.z);
  image->SetSpacing(spacing.x, spacing.y, spacing.z);
  const glm::dvec3 origin = volume.toPatient(glm::dvec3(-1.0));
  image->SetOrigin(origin.x, origin.y, origin.z);
  // VTK: physical = origin + D * (index * spacing), D row-major; glm is column-major. The
  // columns of D need not be orthogonal (gantry tilt), which the GPU mapper takes as it is.
  double direction[9];
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 3; ++column)
      direction[3 * row + column] = m[column][row] / spacing[column];
  }
  image->SetDirectionMatrix(direction);
  auto scalars = Ptr<vtkShortArray>::New();
  scalars->SetName("HU");
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(padded.x) * padded.y * padded.z);
  short* out = scalars->GetPointer(0);
  for (int k = 0; k < padded.z; ++k) {
    for (int j = 0; j < padded.y; ++j) {
      for (int i = 0; i < padded.x; ++i) {
        *out++ = volume.at(std::clamp(i - 1, 0, n.x - 1), std::clamp(j - 1, 0, n.y - 1),
                           std::clamp(k - 1, 0, n.z - 1));
      }
    }
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

// A plane through `point` whose normal points into the kept half (the GPU mapper clips where
// dot(normal, origin - p) > 0, and the polydata mapper keeps the positive side).
Ptr<vtkPlane> keptHalf(const glm::dvec3& point, const glm::dvec3& inward) {
  auto plane = Ptr<vtkPlane>::New();
  plane->SetOrigin(point.x, point.y, point.z);
  const glm::dvec3 normal = glm::normalize(inward);
  plane->SetNormal(normal.x, normal.y, normal.z);
  return plane;
}

// The six faces of {p : low <= (toBox * p)_a <= high}, for an affine `toBox` from patient space.
Ptr<vtkPlaneCollection> boxPlanes(const glm::dmat4& toBox, const glm::dvec3& low,
                                  const glm::dvec3& high) {
  const glm::dmat4 fromBox = glm::inverse(toBox);
  auto planes = Ptr<vtkPlaneCollection>::New();
  for (int axis = 0; axis < 3; ++axis) {
    // The gradient of the box coordinate `axis` in patient space: row `axis` of toBox.
    const glm::dvec3 gradient(toBox[0][axis], toBox[1][axis], toBox[2][axis]);
    planes->AddItem(keptHalf(glm::dvec3(fromBox * glm::dvec4(low, 1.0)), gradient));
    planes->AddItem(keptHalf(glm::dvec3(fromBox * glm::dvec4(high, 1.0)), -gradient));
  }
  return planes;
}

Ptr<vtkPlaneCollection> volumeBoxPlanes(const Volume& volume) {
  return boxPlanes(volume.patientToIndex(), glm::dvec3(-0.5),
                   glm::dvec3(volume.dimensions()) - 0.5);
}

Ptr<vtkPlaneCollection> roiPlanes(const RegionOfInterest& roi) {
  return boxPlanes(roi.patientToUnit(), glm::dvec3(-1.0), glm::dvec3(1.0));
}

Ptr<vtkPolyData> polyDataOf(const Mesh& mesh) {
  auto points = Ptr<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.positions.size()));
  auto normals = Ptr<vtkFloatArray>::New();
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(static_cast<vtkIdType>(mesh.normals.size()));
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto id = static_cast<vtkIdType>(i);
    points->SetPoint(id, mesh.positions[i].x, mesh.positions[i].y, mesh.positions[i].z);
    if (i < mesh.normals.size()) {
      const float normal[3] = {mesh.normals[i].x, mesh.normals[i].y, mesh.normals[i].z};
      normals->SetTypedTuple(id, normal);
    }
  }
  auto triangles = Ptr<vtkCellArray>::New();
  triangles->AllocateExact(static_cast<vtkIdType>(mesh.triangleCount()),
                           static_cast<vtkIdType>(mesh.indices.size()));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const vtkIdType corners[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    triangles->InsertNextCell(3, corners);
  }
  auto polyData = Ptr<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetPolys(triangles);
  if (mesh.normals.size() == mesh.positions.size()) polyData->GetPointData()->SetNormals(normals);
  return polyData;
}

// The lighting terms of our SurfaceShading, as a vtkProperty: VTK's headlight shader computes
// ambient + diffuse * n.z + specular * n.z^power in view space, our Blinn-Phong with the light
// at the eye (half vector = view vector) computes the same with n.v.
void matchSurfaceShading(vtkProperty* property) {
  property->SetInterpolationToPhong();
  property->SetAmbient(reference::SurfaceShading::kAmbient);
  property->SetDiffuse(reference::SurfaceShading::kDiffuse);
  property->SetSpecular(reference::SurfaceShading::kSpecular);
  property->SetSpecularPower(reference::SurfaceShading::kShininess);
  property->BackfaceCullingOff();
}

// The near and far planes of a glm::perspective matrix.
glm::dvec2 nearFarOf(const glm::dmat4& projection) {
  const double a = projection[2][2];
  const double b = projection[3][2];
  return {b / (a - 1.0), b / (a + 1.0)};
}

bool sameClassification(const VisualState& a, const VisualState& b) {
  return a.windowing == b.windowing && a.colorAdjustment == b.colorAdjustment &&
         a.transferFunction == b.transferFunction && a.gradientShading == b.gradientShading &&
         (a.renderMode == RenderMode::MaximumIntensity) ==
             (b.renderMode == RenderMode::MaximumIntensity);
}

}  // namespace

class VtkPeerRenderer::Scene {
 public:
  Scene(const Case& shownCase, int peels) : case_(shownCase), peels_(peels) {
    buildWindow();
    if (shownCase.volume) buildVolume(*shownCase.volume);
    for (const Segment& segment : shownCase.segments) addSegment(segment);
  }

  PeerFrame render(const VisualState& state, const Camera& camera, glm::ivec2 size, double stepMm) {
    if (state.renderMode == RenderMode::DepthComplexity) {
      throw std::invalid_argument("the VTK peer has no depth-complexity mode");
    }
    // Another context (ours, or the other peer's) may be current. VTK's MakeCurrent asks GLX
    // which context is, so it binds this window's whenever it is not.
    window_->MakeCurrent();
    if (size != size_) {
      window_->SetSize(size.x, size.y);
      size_ = size;
    }
    applyState(state, stepMm);
    applyCamera(camera, size);
    PeerFrame frame;
    frame.wallMs = timedRender();
    frame.rgba8TopDown = readPixels();
    return frame;
  }

  [[nodiscard]] int peels() const { return peels_; }

 private:
  // Dual depth peeling (VTK's vtkDualDepthPeelingPass, chosen by UseDepthPeeling with
  // UseDepthPeelingForVolumes) is the only VTK path that sorts translucent meshes *and* puts
  // the ray-cast volume between their layers; plain alpha blending would composite the volume
  // over or under all of them. OcclusionRatio 0: peel until nothing changes or `peels` is
  // reached. Depth peeling needs alpha bit planes and no multisampling.
  void buildWindow() {
    renderer_->SetUseDepthPeeling(1);
    renderer_->SetUseDepthPeelingForVolumes(true);
    renderer_->SetMaximumNumberOfPeels(peels_);
    renderer_->SetOcclusionRatio(0.0);
    // A headlight, like ours: the light VTK creates automatically, kept at the camera.
    renderer_->SetAutomaticLightCreation(1);
    renderer_->SetLightFollowCamera(1);
    renderer_->SetTwoSidedLighting(1);
    window_->SetOffScreenRendering(1);  // under Xvfb: GLX, an unmapped window and an FBO
    window_->SetMultiSamples(0);
    window_->SetAlphaBitPlanes(1);
    window_->AddRenderer(renderer_);
    window_->SetSize(size_.x, size_.y);
  }

  void buildVolume(const Volume& volume) {
    boxPlanes_ = volumeBoxPlanes(volume);
    mapper_->SetInputData(paddedImage(volume));
    mapper_->SetBlendModeToComposite();
    // Our step, not VTK's adaptive one (which coarsens the step to keep a frame rate).
    mapper_->SetAutoAdjustSampleDistances(0);
    mapper_->SetLockSampleDistanceToInputSpacing(0);
    mapper_->SetImageSampleDistance(1.0F);
    // Our renderer jitters each pixel's first sample (docs/design.md, step 6), which turns the
    // wood-grain banding of a fixed step into noise; without it VTK's banding at the same step
    // would dominate the comparison, so both trade banding for noise alike.
    mapper_->SetUseJittering(1);
    // VTK resamples the functions into tables over the data's range (SCALAR, the default), one
    // entry per smallest node distance (our 0.25 HU), rounded up to a power of two: 16384
    // entries for a CT's 4096 HU, llvmpipe's largest texture; a wider data range gets a coarser
    // table (VTK warns). The NATIVE range (the functions' own, our window) would be finer, but
    // VTK 9.1 mapped every sample to one colour with it here.
    mapper_->SetColorRangeType(vtkGPUVolumeRayCastMapper::SCALAR);
    mapper_->SetScalarOpacityRangeType(vtkGPUVolumeRayCastMapper::SCALAR);
    property_->SetColor(color_);
    property_->SetScalarOpacity(opacity_);
    property_->SetInterpolationTypeToLinear();
    property_->SetIndependentComponents(1);
    volume_->SetMapper(mapper_);
    volume_->SetProperty(property_);
    renderer_->AddVolume(volume_);
    hasVolume_ = true;
  }

  void addSegment(const Segment& segment) {
    auto actor = Ptr<vtkActor>::New();
    if (segment.mesh && segment.mesh->triangleCount() > 0) {
      auto mapper = Ptr<vtkPolyDataMapper>::New();
      mapper->SetInputData(polyDataOf(*segment.mesh));
      mapper->ScalarVisibilityOff();
      actor->SetMapper(mapper);
      matchSurfaceShading(actor->GetProperty());
      renderer_->AddActor(actor);
    } else {
      actor->VisibilityOff();
    }
    actors_.push_back(actor);
  }

  void applyState(const VisualState& state, double stepMm) {
    const bool first = !last_.has_value();
    if (hasVolume_ && (first || !sameClassification(state, *last_))) applyClassification(state);
    if (hasVolume_ && stepMm != stepMm_) {
      mapper_->SetSampleDistance(static_cast<float>(stepMm));
      stepMm_ = stepMm;
    }
    if (first || state.roi != last_->roi) applyRoi(state.roi);
    if (first || state.segments != last_->segments || state.renderMode != last_->renderMode) {
      applySegments(state);
    }
    if (first || state.background != last_->background) {
      renderer_->SetBackground(state.background.r, state.background.g, state.background.b);
    }
    last_ = state;
  }

  // VTK keeps colour and opacity apart and straight; our table is premultiplied. Entry i of the
  // table is at firstHu + i * spacingHu; a sample outside the window is transparent, so two
  // points of opacity 0 one table step beyond the ends make that edge, and the functions'
  // clamping keeps everything further out at them. Opacity is per unitDistanceMm, as VTK wants it.
  void applyClassification(const VisualState& state) {
    const bool mip = state.renderMode == RenderMode::MaximumIntensity;
    const reference::ClassificationLut lut(
        state, mip ? reference::LutPurpose::MaximumIntensity : reference::LutPurpose::Compositing);
    const std::vector<glm::vec4>& entries = lut.entries();
    const auto count = entries.size();
    std::vector<double> rgb(3 * count);
    std::vector<double> alpha(count);
    glm::dvec3 straight = lastVisibleColour(entries);
    for (std::size_t i = count; i-- > 0;) {  // backwards: a clear entry takes the next colour
      const glm::dvec4 entry(entries[i]);
      if (entry.a > 0.0) straight = glm::dvec3(entry) / entry.a;
      for (int c = 0; c < 3; ++c) rgb[3 * i + static_cast<std::size_t>(c)] = straight[c];
      alpha[i] = entry.a;
    }
    color_->RemoveAllPoints();
    opacity_->RemoveAllPoints();
    color_->BuildFunctionFromTable(lut.firstHu(), lut.lastHu(), lut.entryCount(), rgb.data());
    opacity_->BuildFunctionFromTable(lut.firstHu(), lut.lastHu(), lut.entryCount(), alpha.data());
    if (!mip) {
      const double below = lut.firstHu() - lut.spacingHu();
      const double above = lut.lastHu() + lut.spacingHu();
      color_->AddRGBPoint(below, rgb[0], rgb[1], rgb[2]);
      color_->AddRGBPoint(above, rgb[3 * count - 3], rgb[3 * count - 2], rgb[3 * count - 1]);
      opacity_->AddPoint(below, 0.0);
      opacity_->AddPoint(above, 0.0);
    }
    property_->SetScalarOpacityUnitDistance(lut.unitDistanceMm());
    if (mip)
      mapper_->SetBlendModeToMaximumIntensity();
    else
      mapper_->SetBlendModeToComposite();
    applyVolumeShading(state.gradientShading && !mip);
  }

  static glm::dvec3 lastVisibleColour(const std::vector<glm::vec4>& entries) {
    for (auto entry = entries.rbegin(); entry != entries.rend(); ++entry) {
      if (entry->a > 0.0F) return glm::dvec3(*entry) / static_cast<double>(entry->a);
    }
    return glm::dvec3(0.0);
  }

  // Approximate only: VTK's volume lighting is its own (see the list at the top).
  void applyVolumeShading(bool shaded) {
    property_->SetShade(shaded ? 1 : 0);
    property_->SetAmbient(reference::SurfaceShading::kAmbient);
    property_->SetDiffuse(reference::SurfaceShading::kDiffuse);
    property_->SetSpecular(reference::SurfaceShading::kSpecular);
    property_->SetSpecularPower(reference::SurfaceShading::kShininess);
  }

  // A box ROI (rotated or not) is six clipping planes. VTK's ray caster allows eight, so the
  // ROI's planes replace the volume box's (see the list at the top). The ellipsoid is ignored:
  // the benchmark scenes use no ROI, so this is a documented limit of the peer.
  void applyRoi(const RegionOfInterest& roi) {
    const bool box = roi.enabled && roi.shape == RoiShape::Box;
    Ptr<vtkPlaneCollection> planes = box ? roiPlanes(roi) : nullptr;
    if (hasVolume_) mapper_->SetClippingPlanes(box ? planes.Get() : boxPlanes_.Get());
    for (const Ptr<vtkActor>& actor : actors_) {
      if (vtkMapper* mapper = actor->GetMapper()) {
        mapper->SetClippingPlanes(box && roi.clipMeshes ? planes.Get() : nullptr);
      }
    }
  }

  // Hybrid draws both; MeshesOnly hides the volume; VolumeOnly and MIP hide the actors.
  void applySegments(const VisualState& state) {
    const bool meshes = usesMeshes(state.renderMode);
    if (hasVolume_) volume_->SetVisibility(usesVolume(state.renderMode) ? 1 : 0);
    for (std::size_t i = 0; i < actors_.size(); ++i) {
      vtkActor* actor = actors_[i];
      if (actor->GetMapper() == nullptr) continue;
      const SegmentAppearance look =
          i < state.segments.size() ? state.segments[i] : SegmentAppearance{};
      actor->SetVisibility(meshes && look.visible && look.opacity > 0.0F ? 1 : 0);
      vtkProperty* property = actor->GetProperty();
      property->SetColor(look.color.r, look.color.g, look.color.b);  // sets all three colours
      property->SetSpecularColor(1.0, 1.0, 1.0);                     // our highlight is white
      property->SetOpacity(look.opacity);
    }
  }

  void applyCamera(const Camera& camera, glm::ivec2 size) {
    vtkCamera* vtk = renderer_->GetActiveCamera();
    vtk->SetPosition(camera.position.x, camera.position.y, camera.position.z);
    vtk->SetFocalPoint(camera.focalPoint.x, camera.focalPoint.y, camera.focalPoint.z);
    vtk->SetViewUp(camera.viewUp.x, camera.viewUp.y, camera.viewUp.z);
    vtk->SetViewAngle(camera.viewAngleDegrees);  // vertical, as ours
    const double aspect = static_cast<double>(size.x) / size.y;
    const glm::dvec2 nearFar = nearFarOf(camera.projection(aspect, case_.sceneBounds()));
    vtk->SetClippingRange(nearFar.x, nearFar.y);
  }

  // The span of our renderer's frames (GlFrameTimer): glFinish, Render(), glFinish, in this
  // window's context (current since render() began). The read-back stays outside, as ours does.
  double timedRender() {
    window_->WaitForCompletion();  // glFinish
    const Clock::time_point start = Clock::now();
    window_->Render();
    window_->WaitForCompletion();
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  }

  // The back buffer, bottom-up, flipped to top-down. The background is already composited, so
  // alpha is set to opaque (VTK leaves the accumulated alpha there).
  std::vector<std::uint8_t> readPixels() {
    window_->GetRGBACharPixelData(0, 0, size_.x - 1, size_.y - 1, 0, pixels_);
    const auto rowBytes = static_cast<std::size_t>(size_.x) * 4;
    const auto rows = static_cast<std::size_t>(size_.y);
    std::vector<std::uint8_t> image(rowBytes * rows);
    const unsigned char* source = pixels_->GetPointer(0);
    for (std::size_t row = 0; row < rows; ++row) {
      std::memcpy(image.data() + row * rowBytes, source + (rows - 1 - row) * rowBytes, rowBytes);
    }
    for (std::size_t i = 3; i < image.size(); i += 4) image[i] = 255;
    return image;
  }

  const Case& case_;
  int peels_;
  glm::ivec2 size_{320, 180};
  Ptr<vtkRenderWindow> window_ = Ptr<vtkRenderWindow>::New();
  Ptr<vtkRenderer> renderer_ = Ptr<vtkRenderer>::New();
  Ptr<vtkGPUVolumeRayCastMapper> mapper_ = Ptr<vtkGPUVolumeRayCastMapper>::New();
  Ptr<vtkVolumeProperty> property_ = Ptr<vtkVolumeProperty>::New();
  Ptr<vtkColorTransferFunction> color_ = Ptr<vtkColorTransferFunction>::New();
  Ptr<vtkPiecewiseFunction> opacity_ = Ptr<vtkPiecewiseFunction>::New();
  Ptr<vtkVolume> volume_ = Ptr<vtkVolume>::New();
  Ptr<vtkPlaneCollection> boxPlanes_;
  Ptr<vtkUnsignedCharArray> pixels_ = Ptr<vtkUnsignedCharArray>::New();
  std::vector<Ptr<vtkActor>> actors_;
  bool hasVolume_ = false;
  double stepMm_ = 0.0;
  std::optional<VisualState> last_;
};

VtkPeerRenderer::VtkPeerRenderer(const Case& shownCase, int peels)
    : scene_(std::make_unique<Scene>(shownCase, peels)) {}

VtkPeerRenderer::~VtkPeerRenderer() = default;

PeerFrame VtkPeerRenderer::render(const VisualState& state, const Camera& camera, glm::ivec2 size,
                                  double stepMm) {
  return scene_->render(state, camera, size, stepMm);
}

int VtkPeerRenderer::peels() const { return scene_->peels(); }

}  // namespace diaphane::bench
