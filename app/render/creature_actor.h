#pragma once
// One creature's skinned mesh in VTK, in up to three levels of detail: every triangle (the still
// picture), the level drawn in motion, and the one for a creature seen so small that it has more
// triangles than pixels. The coarser levels are made beside the window (seconds for a big
// creature) and draw only the vertices their triangles use: only those are skinned and uploaded.

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkTexture.h>

#include <array>
#include <memory>
#include <vector>

#include "polyp/anim/evaluate.h"

namespace polyp::app {

class CreatureActor {
 public:
  using Rgb = std::array<unsigned char, 3>;
  static constexpr Rgb kClay = {219, 204, 189};      ///< a part without a colour of its own
  static constexpr Rgb kWhite = {255, 255, 255};     ///< a part that shows the skin's own look
  static constexpr unsigned char kAroundInner = 90;  ///< the opacity of a part holding inner parts
  /// The creature's mesh at rest, in the given colour for each part; with `levelOfDetail`, the
  /// coarser levels are started beside the caller. A part with inner parts (a nucleus) is drawn
  /// translucent, so they show through it.
  CreatureActor(const anim::Creature& creature, const std::vector<Rgb>& partColours, bool levelOfDetail);
  ~CreatureActor();
  CreatureActor(const CreatureActor&) = delete;
  CreatureActor& operator=(const CreatureActor&) = delete;

  vtkActor* actor() { return actor_.Get(); }
  const vtkActor* actor() const { return actor_.Get(); }
  /// Skins what is drawn to the creature's pose (the other levels when they are next drawn).
  void update(const anim::Creature& creature, const anim::CreaturePose& pose);
  /// Still (every triangle) or in motion; in motion, `pixels` is about how many the creature
  /// covers on screen: with more triangles in motion than that, the distant level is drawn.
  void show(bool moving, double pixels);
  /// Whether the coarser levels are made (or none is being made).
  bool detailReady() const;
  /// Stops making the coarser levels (they are not needed: the actor is about to go); the worker
  /// ends soon, and is joined when the actor goes.
  void cancelDetail();
  /// Colours each part (vertices take their part's colour).
  void setPartColours(const std::vector<Rgb>& colours);
  /// Hides the surface of the parts marked true (only drawn cells can be picked).
  void setHidden(const std::vector<bool>& hidden);
  /// The part a drawn cell belongs to, or -1.
  int partOfCell(vtkIdType cell) const;

 private:
  struct Level;
  struct Job;
  void adoptLevels();
  void draw(int level);
  void pose(Level& level);
  void upload(Level& level);
  void fillColours(Level& level);

  std::shared_ptr<const anim::SkinBinding> skin_;
  std::array<std::unique_ptr<Level>, 3> levels_;  ///< full, in motion, distant (empty until made)
  int drawn_ = 0;
  vtkNew<vtkActor> actor_;
  anim::SkinMatrices matrices_;  ///< the latest pose's
  bool posedOnce_ = false;
  std::vector<Rgb> colours_;
  std::vector<unsigned char> alpha_;  ///< per part: a part with inner parts is translucent
  std::vector<bool> hidden_;
  std::shared_ptr<Job> job_;
  vtkSmartPointer<vtkTexture> texture_;  ///< the skin's base-colour image, or null
  double textureShare_ = 1.0;            ///< the image's part of the texture's width
};

}  // namespace polyp::app
