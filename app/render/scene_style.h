#pragma once
// The look shared by the viewport and offscreen renders: background, lights, the framing camera.

#include <vtkRenderer.h>

#include "polyp/anim/scene.h"

namespace polyp::app {

/// The deep-water gradient background and a key/fill/back light kit.
void styleRenderer(vtkRenderer* renderer);

/// Looks at the origin from direction `from`, the whole visible scene in view (or a 100-unit box
/// when it is empty), slightly closer than VTK's fit.
void frameCamera(vtkRenderer* renderer, const anim::Vec3& from);

/// The saved camera of a project onto a renderer.
void applyCamera(vtkRenderer* renderer, const anim::ViewCamera& camera);

/// The renderer's camera, to save with a project.
anim::ViewCamera cameraOf(vtkRenderer* renderer);

}  // namespace polyp::app
