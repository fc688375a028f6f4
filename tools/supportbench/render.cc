// `supportbench render`: depth, label and colour images, camera JSON and the registered
// cloud of one scene, as `generate` writes them into each scene folder.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "scenes/scene_io.h"
#include "sim/render/outputs.h"
#include "tools/supportbench/commands.h"
#include "tools/supportbench/flag_values.h"

namespace supportbench::cli {
namespace {

// --distance: beyond the sensor's 4 m range a camera sees nothing; far beyond it the view
// matrices lose all precision (1e308 overflowed), so the flag stops at 100 m.
constexpr NumberRange<double> kDistanceRange_m{0.01, 100};

struct RenderArgs {
  std::string scene_path;
  std::string out_dir;
  int views = 3;
  std::string noise = "on";
  std::optional<std::uint64_t> seed;
  double distance_m = ViewRig{}.distance_m;
  double elevation_deg = ViewRig{}.elevation_deg;
};

}  // namespace

std::function<int()> RenderSetup(CLI::App& sub, const HeavyLayers& layers) {
  auto args = std::make_shared<RenderArgs>();
  sub.add_option("scene", args->scene_path, "Scene file (supportbench.scene JSON)")->required();
  sub.add_option("--out", args->out_dir,
                 "Scene folder to write depth/, label/, rgb/, scene_camera.json, cloud.pcd")
      ->required();
  AddNumberOption(sub, "--views", &args->views, "Number of cameras around the pile (0 = none)",
                  NumberRange<int>{0, 999});
  sub.add_option("--noise", args->noise, "Sensor model: on (noise, dropout) or off (clean)")
      ->capture_default_str();
  AddSeedOption(sub, "--seed", &args->seed,
                "Sensor noise seed (default: the scene's seed, else 0)");
  AddNumberOption(sub, "--distance", &args->distance_m,
                  "Camera distance from the pile centre (m, 0.01 to 100)", kDistanceRange_m);
  AddNumberOption(sub, "--elevation", &args->elevation_deg,
                  "Camera elevation above horizontal (deg, strictly between -90 and 90)");
  return [args]() {
    // Flags first, so a bad flag never costs a render.
    if (args->noise != "on" && args->noise != "off") {
      throw UsageError("--noise must be on or off, got \"" + args->noise + "\"");
    }
    if (!(std::abs(args->elevation_deg) < 90)) {
      throw UsageError("--elevation " + ShortNumber(args->elevation_deg) +
                       ": must be strictly between -90 and 90 (degrees)");
    }
    RenderOptions options;
    options.rig.num_views = args->views;
    options.rig.distance_m = args->distance_m;
    options.rig.elevation_deg = args->elevation_deg;
    options.sensor.noise = args->noise == "on";
    try {
      options.Validate();
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    // Scene, seed, render.
    const Scene scene = ReadSceneFile(args->scene_path);
    options.sensor.seed = args->seed ? *args->seed : scene.seed.value_or(0);
    CreateOutputFolder(args->out_dir, "--out");  // an unusable --out is exit 2 before rendering
    WriteRenderedViews(scene, options, args->out_dir);
    std::cout << fmt::format("{}: {} views, noise {}, seed {} -> {}\n", scene.name, args->views,
                             args->noise, options.sensor.seed, args->out_dir);
    return 0;
  };
}

}  // namespace supportbench::cli
