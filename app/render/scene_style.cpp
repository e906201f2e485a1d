#include "scene_style.h"

#include <vtkCamera.h>
#include <vtkLightKit.h>
#include <vtkNew.h>

#include <cmath>

namespace polyp::app {

void styleRenderer(vtkRenderer* renderer) {
  renderer->GradientBackgroundOn();
  renderer->SetBackground(0.02, 0.10, 0.20);
  renderer->SetBackground2(0.10, 0.32, 0.45);
  vtkNew<vtkLightKit> lights;  // key, fill and back lights: tentacles facing the camera stay readable
  lights->AddLightsToRenderer(renderer);
}

void frameCamera(vtkRenderer* renderer, const anim::Vec3& from) {
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(from.x(), from.y(), from.z());
  if (std::abs(from.normalized().y()) > 0.99)
    camera->SetViewUp(0.0, 0.0, 1.0);
  else
    camera->SetViewUp(0.0, 1.0, 0.0);
  double bounds[6];
  renderer->ComputeVisiblePropBounds(bounds);
  if (bounds[0] > bounds[1]) {
    renderer->ResetCamera(-50, 50, -50, 50, -50, 50);  // an empty scene: room to paint in
  } else {
    renderer->ResetCamera();
  }
  camera->Dolly(1.15);
  renderer->ResetCameraClippingRange();
}

void applyCamera(vtkRenderer* renderer, const anim::ViewCamera& c) {
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(c.position.data());
  camera->SetFocalPoint(c.focalPoint.data());
  camera->SetViewUp(c.viewUp.data());
  camera->SetViewAngle(c.viewAngle);
  renderer->ResetCameraClippingRange();
}

anim::ViewCamera cameraOf(vtkRenderer* renderer) {
  vtkCamera* camera = renderer->GetActiveCamera();
  anim::ViewCamera c;
  camera->GetPosition(c.position.data());
  camera->GetFocalPoint(c.focalPoint.data());
  camera->GetViewUp(c.viewUp.data());
  c.viewAngle = camera->GetViewAngle();
  return c;
}

}  // namespace polyp::app
