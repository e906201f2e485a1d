#pragma once
// A polydata mapper that uploads the triangles only when they change, not with every pose.

#include <vtkOpenGLPolyDataMapper.h>

namespace polyp::app {

/// VTK 9.1's vtkOpenGLPolyDataMapper::BuildIBO compares the cells' state against a scratch state
/// that still holds the whole dataset's modification time (left in it by BuildBufferObjects), so
/// every new pose rebuilds and re-uploads the index buffer of every triangle (a 1,000-tentacle
/// creature: ~13 ms a frame). This mapper starts that comparison from the cells' state alone, as
/// later VTK versions do: the index buffer is rebuilt when the cells, the representation or the
/// edge flags change.
class SteadyIndexMapper : public vtkOpenGLPolyDataMapper {
 public:
  static SteadyIndexMapper* New();
  vtkTypeMacro(SteadyIndexMapper, vtkOpenGLPolyDataMapper)
      /// How many times the index buffers were built (tests: not once per pose).
      int indexBuilds() const {
    return indexBuilds_;
  }

 protected:
  SteadyIndexMapper() = default;
  ~SteadyIndexMapper() override = default;
  void BuildIBO(vtkRenderer* renderer, vtkActor* actor, vtkPolyData* poly) override;

 private:
  int indexBuilds_ = 0;
  vtkStateStorage built_;  ///< the state the index buffers were last built for
};

}  // namespace polyp::app
