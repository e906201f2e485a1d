#pragma once
// VTK geometry of a scene: one skinned mesh actor per creature, joint dots, the picked joint and
// the stroke being drawn. Updated in place every frame (no pipeline rebuilds while playing).

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <array>
#include <memory>
#include <vector>

#include "polyp/anim/evaluate.h"
#include "polyp/model/core/mesh.h"

namespace polyp::app {

class CreatureActor;

class SceneActors {
 public:
  explicit SceneActors(vtkRenderer* renderer);
  ~SceneActors();

  /// Builds the actors of a new scene (rest mesh topology, part colours).
  void rebuild(const anim::Scene& scene);
  /// Moves every vertex and joint to `pose` (same scene as the last rebuild).
  void update(const anim::Scene& scene, const anim::ScenePose& pose);
  /// Makes each creature's level of detail (model::coarserTriangles, over the same vertices) beside
  /// the caller from the next rebuild on: a window's frames in motion draw it (off by default:
  /// offscreen renders draw stills only).
  void setLevelOfDetail(bool on) { levelOfDetail_ = on; }
  /// Frames in motion (playing, drawing, dragging the view) draw each creature's level of detail
  /// once it is made; still frames draw every triangle.
  void setMoving(bool moving);
  /// Whether every creature's level of detail is made (or none is being made).
  bool levelOfDetailReady() const;
  /// Shows or hides the joint dots (hidden in rendered frames).
  void setJointsVisible(bool visible) { jointsActor_->SetVisibility(visible); }
  /// The highlighted joint (world position), or none.
  void setHighlight(const anim::Vec3* position);
  /// The polyline of the stroke being drawn, in world coordinates (empty: hidden).
  void setStroke(const std::vector<anim::Vec3>& points);
  /// Tints the selected parts of the creature (the others get their own colours back).
  void setSelection(const anim::Scene& scene, int creature, const std::vector<int>& parts);
  /// Hides the surface of the parts marked true (the outliner's eye), of one creature.
  void setHiddenParts(int creature, const std::vector<bool>& hidden);
  /// The painted shape (Model mode), drawn as clay; empty hides it.
  void setPaintedMesh(const model::TriangleMesh& mesh);
  vtkActor* paintedActor() { return paintedActor_.Get(); }
  /// The target handle (world position), or none.
  void setHandle(const anim::Vec3* position);
  bool handleVisible() const { return handleActor_->GetVisibility(); }
  /// The parent's ghost while drawing: its effector's path over its cycle (empty: hidden).
  void setGhost(const std::vector<anim::Vec3>& points);
  /// Points of the ghost shown now (0 when hidden).
  vtkIdType ghostPoints() const { return ghostActor_->GetVisibility() ? ghost_->GetNumberOfPoints() : 0; }
  /// The ghost's points (world), empty when hidden.
  std::vector<anim::Vec3> ghostPath() const;
  /// Viewport aids: each animated part's trajectory (world polylines, one per part) …
  void setTrajectories(const std::vector<std::vector<anim::Vec3>>& lines);
  vtkIdType trajectoryPoints() const {
    return trajectoriesActor_->GetVisibility() ? trajectories_->GetNumberOfPoints() : 0;
  }
  /// … its effector joints and the targets they reach for now (empty: hidden).
  void setEffectors(const std::vector<anim::Vec3>& effectors, const std::vector<anim::Vec3>& targets);
  vtkIdType effectorsShown() const {
    return effectorsActor_->GetVisibility() ? effectors_->GetNumberOfPoints() : 0;
  }
  /// Part colours (on) or one clay colour for the whole creature (off); applied with the selection.
  void setPartColours(bool on) { partColours_ = on; }
  /// Which creature and part own a cell of a creature actor (for picking), or {-1, -1}.
  std::pair<int, int> partOfCell(vtkActor* actor, vtkIdType cell) const;
  std::vector<vtkActor*> meshActors() const;

 private:
  /// About how many pixels an actor covers in the view (its bounding sphere's disc, at most the view).
  double pixelsCovered(vtkActor* actor) const;
  vtkRenderer* renderer_;
  std::vector<std::unique_ptr<CreatureActor>> creatures_;
  std::vector<std::vector<std::array<unsigned char, 3>>> partColourTable_;  ///< per creature, per part
  vtkNew<vtkPolyData> joints_;
  vtkNew<vtkActor> jointsActor_;
  vtkNew<vtkPolyData> highlight_;
  vtkNew<vtkActor> highlightActor_;
  vtkNew<vtkPolyData> stroke_;
  vtkNew<vtkActor> strokeActor_;
  vtkNew<vtkPolyData> painted_;
  vtkNew<vtkActor> paintedActor_;
  vtkNew<vtkPolyData> handle_;
  vtkNew<vtkActor> handleActor_;
  vtkNew<vtkPolyData> ghost_;
  vtkNew<vtkActor> ghostActor_;
  vtkNew<vtkPolyData> trajectories_;
  vtkNew<vtkActor> trajectoriesActor_;
  vtkNew<vtkPolyData> effectors_;
  vtkNew<vtkActor> effectorsActor_;
  vtkNew<vtkPolyData> targets_;
  vtkNew<vtkActor> targetsActor_;
  bool partColours_ = true;
  /// Creature i's part colours as shown (nothing selected).
  std::vector<std::array<unsigned char, 3>> shownColours(const anim::Creature& creature, std::size_t i) const;
  bool levelOfDetail_ = false;
};

}  // namespace polyp::app
