# libanim: the animation model, plain C++20 + Eigen (docs/architecture.md).
add_library(polyp_anim STATIC
  src/bend.cpp
  src/creature.cpp
  src/cycles.cpp
  src/collision.cpp
  src/evaluate.cpp
  src/group.cpp
  src/groups.cpp
  src/tools.cpp
  src/mass_spring.cpp
  src/part.cpp
  src/secondary.cpp
  src/skin.cpp
  src/stroke.cpp
  src/sync.cpp
  src/trajectory.cpp
  # Motion layers (motion/layer.h): the stack, and one file a kind.
  src/motion/layer.cpp
  src/motion/stack.cpp
  src/motion/motion.cpp
  src/motion/stroke_layer.cpp
  src/motion/drawn.cpp
  src/motion/joint.cpp
  src/motion/travel.cpp
  src/motion/wave.cpp
  src/motion/clip.cpp
  src/motion/from_stroke.cpp
)
add_library(polyp::anim ALIAS polyp_anim)
target_include_directories(polyp_anim PUBLIC include)
target_link_libraries(polyp_anim PUBLIC Eigen3::Eigen)
target_link_libraries(polyp_anim PRIVATE OpenMP::OpenMP_CXX)
set_target_properties(polyp_anim PROPERTIES POSITION_INDEPENDENT_CODE ON)
polyp_target_warnings(polyp_anim)
set_target_properties(polyp_anim PROPERTIES POSITION_INDEPENDENT_CODE ON)  # plugins (shared modules) link it too
