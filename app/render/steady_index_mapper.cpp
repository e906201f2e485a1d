#include "steady_index_mapper.h"

#include <vtkObjectFactory.h>

namespace polyp::app {

vtkStandardNewMacro(SteadyIndexMapper);

void SteadyIndexMapper::BuildIBO(vtkRenderer* renderer, vtkActor* actor, vtkPolyData* poly) {
  this->TempState.Clear();  // what BuildIBO appends is then the cells' state only
  this->Superclass::BuildIBO(renderer, actor, poly);
  if (built_ != this->IBOBuildState) {  // the superclass rebuilt the index buffers
    built_ = this->IBOBuildState;
    ++indexBuilds_;
  }
}

}  // namespace polyp::app
