// polyp-cli: the Polyp libraries, headless, for scripting, batch export, tests and benchmarks.

#include <cstring>
#include <iostream>

#include "commands.h"
#include "polyp/anim/types.h"
#include "polyp/plugin/registry.h"

namespace {

constexpr const char* kHelp = R"(usage: polyp-cli COMMAND [ARGS]

Commands:
  demo anemone [--tentacles N] [--joints J] [--seed S] [--animated] -o FILE.polyp
      Build the demo anemone (default 8 tentacles of 21 joints) and save it.
  demo coral [--branches N] [--polyps M] [--seed S] -o FILE.polyp
      Build the three-level demo coral: body, N branches (default 6), M polyps per branch (4).
      --animated (either demo): the body swings side to side, its first detail circles, in a
      6 s scene loop.
  demo test1|test2|anemone-study|flower|pole|levels [--animated] -o FILE.polyp
      The report's prototype scenes, in its world coordinates and object order (part k is its
      object k): Levels has three levels, Flower petals on a stem.
  demo euglena [--animated] -o FILE.polyp
      The euglena the report could not animate (§5): a spindle body with an inner nucleus and
      eyespot (carried by its skin) and a flagellum. --animated: it swims round a loop, sways and
      contracts, the flagellum beating with a travelling wave; a 4 s loop.
  demo jellyfish [--animated] -o FILE.polyp
      A bell with eight tentacles. --animated: the bell contracts and dilates (a stretch, the
      volume kept) as it swims up and sinks, drifting; the tentacles undulate and trail; 4 s.
  demo flowers [--count N] -o FILE.polyp
      N of the prototype's flowers (default 3) on a bed: stem_i, petal_i_1..petal_i_10.
  replay LOG.json [--polyp] [-o OUT.polyp]
      Replay a log recorded in the report's prototype (data/prototype/README.md) in its scene:
      each stroke on its object and effector, each paste (scaled by the height ratio, the logged
      effectors), each delete, in order, played as the prototype played it: its stroke filter,
      every stroke mirrored into a back-and-forth, each cycle on its own timeline (no scene
      loop), its secondary motion (own velocity skinning on the details by its law, no induced
      motion; set model=… changes it). --polyp: by Polyp's rules (closed strokes kept closed,
      the cycles fitted to one seamless loop, Polyp's secondary motion). Prints what applied and
      the parts animated. A log naming a scene or object that does not exist is refused with
      what is missing.
  info FILE.polyp [--json]
      The part hierarchy (indented by depth), the parent of each, joint and vertex counts, what
      moves each part (its motion layers: bend, stretch, both, per-joint, wave, travel, clip —
      with --json each layer's kind, start, cycle and what it drives), and the groups; with
      several creatures, each under its name.
  stroke FILE.polyp --part NAME (--effector J [--pivot K] [--wave] | --translate) --input STROKE.json
         [--at T] [--clean-path] [--cycles extract|none] [--loop auto|closed|pingpong]
         [--speed X] [--deform auto|bend|stretch|both] -o OUT.polyp
      Apply a recorded stroke to a part as if drawn in the window; its first sample plays at
      scene time T (s). The stroke makes what the window's would: from a joint past the part's
      effector, that joint's own trajectory (a per-joint motion, as with --pivot); else the
      part's own motion; with --wave a wave along the part (the Animate bar's Draw Wave).
      --deform: bend toward the stroke (the report's law), stretch (the part lengthens and
      shortens with the stroke's reach along its axis, its section by 1/√s: volume kept), or
      both; auto (the default) reads the stroke: along the part (within 30°) stretches, across
      (beyond 60°) bends, between does both.
      --pivot K (0 < K < J): a per-joint motion, on top of the part's own: joint K's frame, as
      the motions nearer the root pose it, carries the stroke, and the joints past K bend so that
      joint J follows it (one stroke per joint; another from J replaces it). The stroke is given
      as if the chain were at rest up to K. --pivot 0: the part's own motion, whatever the joint.
      --translate (a root part, the stroke drawn from its root joint): the whole creature travels
      along the stroke, cyclically, and its details trail behind (velocity skinning of the
      translation); the part's own bending motion, if any, stays.
      --clean-path drops the approach before the real motion (cut at a pause of 120 ms or more,
      else at the first turn); --cycles extract averages several drawn repetitions into one
      cycle (back-and-forth or loop, chosen by --loop auto); --speed 2 plays twice as fast.
  collisions FILE.polyp [--samples N] [--depth D] [--resolve [--margin M]] [--json]
      Where parts pass through each other over the scene's loop: each part a chain of capsules
      (its posed bones, each with the radius of the rest skin round it; pairs that touch at rest
      left out), N samples (default 12); a pair counts as through when deeper than D (0.25) of
      the thinner capsule's radius. Prints the samples with a pair through, the deepest, and the
      pairs of parts. --resolve: with each creature's contacts resolved in its pose (parts pushed
      out of those posed before them, M units of clearance), as it will play (not saved yet).
  pose FILE.polyp --time T [--json]
      World positions of every joint at scene time T (seconds).
  set FILE.polyp (--part NAME[,NAME...] | --all | --scene) KEY=VALUE... -o OUT.polyp
      Secondary-motion settings. Part keys: secondary=on|off,
      model=velocity_skinning|mass_spring|prototype (the report's prototype's own velocity
      skinning, no induced motion, as a replayed log plays), own_gain=K, induced_gain=K (how
      floppy: 0 = stiff),
      blend_low=S, blend_high=S (attachment speeds, part lengths per second, between which the
      induced motion takes over from the drawn one), inner=on|off (the part lies inside its parent,
      a nucleus or a seed: carried by the parent's skin deformation, every joint where the
      parent's skinning takes it, rather than by one attachment joint; no motion of its own).
      Scene keys (--scene): secondary=on|off,
      magnitude=X (scales every part's gains).
  sync FILE.polyp --part NAME [--off] -o OUT.polyp
      Synchronize a part's motion to its parent's: its turns are time-warped onto the parent's
      turns, whatever number of back-and-forths each has (--off plays it as drawn again).
  paste FILE.polyp --from NAME (--to NAME[,NAME...] | --to-siblings | --to-similar)
        [--with-secondary] -o OUT.polyp
      Copy a part's motion onto others (report §3.4.1): the stroke scaled by the ratio of chain
      lengths, the effector at the same scaled rest distance from the root (the same fraction of
      the chain); similar parts are those within 20% of the reference's chain length and joint
      count.
  orient FILE.polyp (--parts NAME[,NAME...] | --group NAME) --mode local|random|target|global|mirror
         [--seed S] [--target x,y,z] [--reference NAME] [--normal x,y,z] [--point x,y,z] -o OUT.polyp
      Turn motions about each part's rest axis (report §3.4.2): local (the reference's, else
      none), random (seeded), toward a target point, aligned with a reference in world space;
      or mirror them across a plane (default x = 0; mirroring twice gives the original back).
  timing FILE.polyp (--parts NAME[,NAME...] | --group NAME) --mode same|random|stroke|anchor
         [--reference NAME]
         [--seed S] [--stroke WORLD_STROKE.json] [--at T] -o OUT.polyp
      Timing patterns (report §3.4.3), from the reference's start (default: the first part):
      the same start, a random offset within each cycle (seeded), the time of a drawn gradient
      stroke at the point nearest each part's effector, or anchored to start at scene time T.
      With --group, a group of groups is treated per sub-group: its members share one random
      orientation or timing offset (their mean stroke time), while the sub-groups differ.
  group FILE.polyp [--name NAME (--parts NAME[,NAME...]) (--groups NAME[,NAME...]) | --remove NAME]
        -o OUT.polyp
      Named groups of parts and of groups (groups of groups: e.g. one group per flower's petals,
      then a group of the flowers). --name creates or replaces a group; --remove deletes one
      (groups containing it lose it). Without --name or --remove, lists the groups.
  wave FILE.polyp --part NAME[,NAME...] --amplitude DEG --wavelength W --period S [--decay D]
       [--at T] [--axis x,y,z] -o OUT.polyp
  wave FILE.polyp --part NAME[,NAME...] --off -o OUT.polyp
      A travelling wave along each part, from its root to its tip, over what it already does (its
      drawn motion or clip; its details ride on it): the bone starting at the fraction u of the
      part's length turns by DEG·D^u·sin(2π(u/W − (t − T)/S)) about the axis (part frame,
      default 0,0,1; the rest axis is +y). W in part lengths (default 1), S seconds a period, D
      the amplitude at the tip over that at the root (default 1). The wave's period is retimed
      with the scene loop like any cycle. --off removes it.
  loop FILE.polyp (--length SECONDS | --auto) -o OUT.polyp
      Set the scene loop: every cycle (drawn, synced, an imported clip, a mass-spring bake) is
      retimed by the least change that repeats it a whole number of times within it — a parent
      as many times as its synced details' cycles need — so pose(t) = pose(t + loop) for the
      whole scene (0 turns it off). --auto picks the fewest repeats of the longest cycle that
      retime the others by 5% or less.
  model REGIONS.json -o OUT.polyp|MESH.obj|.off|.ply|.stl
      Paint a shape from strokes (Matisse style): each brush stroke or closed outline, drawn in
      its view plane, becomes a round 3D part around the region's skeleton, blending locally with
      what it touches. OUT.polyp: rigged from the strokes, one part per stroke, its parent the
      stroke it starts on; a mesh file: the closed mesh alone. REGIONS.json: {"polyp_regions": 1,
      "strokes": [{"points": [[x, y], ...], "width": W, "widths": [W, ...], "outline": false,
      "view": {"origin": [x,y,z], "right": [x,y,z], "up": [x,y,z]}, "on_surface": true}, ...]}
      (widths: one per point, a tapering stroke; on_surface: start on the shape painted before).
      Strokes are numbered from 0 in order.
  repaint FILE.polyp [--remove ID[,ID...]] [--replace ID --with ONE_STROKE.json] [--add REGIONS.json]
          -o OUT.polyp
      Edit a painted, rigged (and animated) shape: remove strokes, repaint one (it keeps its id),
      add more (placed on what is painted); the shape and the rig are rebuilt and every part whose
      stroke remains keeps its name, settings and motion (unchanged chains: the same motion).
  rig MESH.obj|.off|.ply|.stl [--progress] [--name NAME] [--max-hole EDGES] -o OUT.polyp
      Rig a mesh: repair it (weld, drop degenerate faces, orient, close holes of up to EDGES
      edges, default 200), take its curve skeleton (mean curvature flow),
      cut loops where thinnest, split it into linear parts, root = the part of largest volume,
      details breadth-first over junctions, joints along each part, bone-heat skin weights.
      A mesh of several separate pieces gives one creature per piece (NAME_1, NAME_2…, largest
      first). What was repaired and decided is printed on stderr; a mesh that cannot be repaired
      is refused with the reason (non-manifold edge, hole too large, no volume, …).
  export FILE.polyp -o OUT.glb|.gltf|.obj|.ply|.stl [--frames A:B] [--fps F] [--tolerance T]
      glTF 2.0 (binary .glb, or .gltf with the buffer embedded): the mesh, one skin whose joint
      tree mirrors the part hierarchy (joints named <part>_j<joint>), and the scene loop as one
      clip sampled at F frames per second (default 30); --tolerance keeps only the keyframes that
      keep every joint within T × the creature's size of every sample (0.001: 0.1%). Mesh formats: the skinned shape at frame
      0, or every frame A…B as OUT_0012.obj and so on (frame f at time f / F).
  import SKINNED.glb|.gltf|.fbx|.dae|…|MESH.obj|.ply|.stl|.off -o OUT.polyp [--max-memory GB]
         [--max-seconds S]
      A skinned glTF (from Blender, or Polyp's own export) becomes a creature: the skeleton is
      split at its branch joints into linear parts (Polyp's <part>_j<joint> names are followed),
      the weights kept, and its first clip plays as keyframes on the parts. A mesh file is
      repaired and rigged as by the rig command (default options). Other formats (FBX, COLLADA
      and more through Assimp, or a plugin's) are read in a child process that may use GB more
      memory (default 4) for S seconds (default 60); past either, the file is refused, saying
      which limit it hit.
  render FILE.polyp -o FOLDER/|VIDEO.mp4|VIDEO.gif [--frames A:B] [--fps F] [--size WxH]
         [--view x,y,z]
      Render frames offscreen through VTK (an X display is needed: use xvfb-run without one):
      PNG files FOLDER/frame_0000.png… of the whole loop (or frames A…B) at F frames per second
      (default 30), 640×480 by default, seen from the saved camera (or from direction x,y,z).
      A .mp4 or .gif name encodes them with ffmpeg, when it is installed.
  plugins [--load FOLDER]
      The plugins found (built-in, $POLYP_PLUGIN_PATH, <polyp-cli folder>/plugins, and FOLDER),
      each loaded or refused with the reason (e.g. built for another plugin API version).
      Exporters and importers are chosen by file extension in export and import.
  bench FILE.polyp [--frames N] [--contact]
      Median milliseconds per frame of evaluate + skin over N frames (default 200); --contact:
      with contact between parts resolved (as collisions --resolve).

Stroke file: {"polyp_stroke": 1, "frame": "part"|"world", "samples": [[t_ms, x, y, z], ...]}
Joints are numbered from the part's root, 0 first; the effector is a joint number.
On bad input polyp-cli exits with status 1, prints one line on stderr and writes nothing.
)";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0 ||
      std::strcmp(argv[1], "help") == 0) {
    std::cout << kHelp;
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  try {
    using namespace polyp::cli;
    // Plugins first: a project may name a plugin's secondary-motion model.
    (void)polyp::plugin::Registry::instance();
    if (command == "demo") return demo(Args(argc, argv, 2, {"animated"}));
    if (command == "replay") return replay(Args(argc, argv, 2, {"polyp"}));
    if (command == "info") return info(Args(argc, argv, 2, {"json"}));
    if (command == "stroke") return stroke(Args(argc, argv, 2, {"clean-path", "translate", "wave"}));
    if (command == "pose") return pose(Args(argc, argv, 2, {"json"}));
    if (command == "bench") return bench(Args(argc, argv, 2, {"contact"}));
    if (command == "collisions") return collisions(Args(argc, argv, 2, {"json", "resolve"}));
    if (command == "set") return set(Args(argc, argv, 2, {"all", "scene"}));
    if (command == "sync") return sync(Args(argc, argv, 2, {"off"}));
    if (command == "wave") return wave(Args(argc, argv, 2, {"off"}));
    if (command == "loop") return loop(Args(argc, argv, 2, {"auto"}));
    if (command == "orient") return orient(Args(argc, argv, 2, {}));
    if (command == "timing") return timing(Args(argc, argv, 2, {}));
    if (command == "group") return group(Args(argc, argv, 2, {}));
    if (command == "export") return exportScene(Args(argc, argv, 2, {}));
    if (command == "import") return importScene(Args(argc, argv, 2, {}));
    if (command == "plugins") return plugins(Args(argc, argv, 2, {}));
    if (command == "render") return render(Args(argc, argv, 2, {}));
    if (command == "rig") return rig(Args(argc, argv, 2, {"progress"}));
    if (command == "model") return model(Args(argc, argv, 2, {}));
    if (command == "repaint") return repaint(Args(argc, argv, 2, {}));
    if (command == "paste")
      return paste(Args(argc, argv, 2, {"to-siblings", "to-similar", "with-secondary"}));
    std::cerr << "polyp-cli: unknown command '" << command << "' (see polyp-cli --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "polyp-cli " << command << ": " << e.what() << "\n";
    return 1;
  }
}
