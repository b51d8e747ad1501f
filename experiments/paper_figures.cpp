// The seed paper's Figs. 5-8, reproduced: the embedded `paper` scenario planned in paper mode,
// one figure per stage (initial, curvature, safety, equal length) with the paper's lengths beside
// ours in the legend and every broken constraint marked at its certified witness; then the same
// scenario in optimal mode (optimal.png, optimal_profiles.png).
//
//   paper_figures [--output DIR]     (default DIR: figures)
#include "plan.h"
#include "plan_figures.h"
#include "plan_output.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <iostream>

using namespace phplan;

namespace {

struct PaperFigure {
  const char* stage;
  const char* file;
  const char* title;
  std::array<const char*, 2> paper_lengths;  // UAV1, UAV2 as printed in the paper
  bool offsets;
};

constexpr PaperFigure kFigures[] = {
    {"initial", "fig5_initial.png", "Fig. 5 - initial paths, c0 = c5 = 1", {"35.96", "35.92"}, false},
    {"curvature", "fig6_curvature.png", "Fig. 6 - after the curvature stage: |κ| ≤ 1/ρ", {"40.69", "37.13"}, false},
    {"safety", "fig7_safety.png", "Fig. 7 - after the safety stage: clearance ≥ d_s", {"42.57", "41.12"}, true},
    {"equal_length", "fig8_equal_length.png", "Fig. 8 - equal lengths: simultaneous arrival", {"42.57", "42.57"}, true},
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"the seed paper's Figs. 5-8 and the optimal plan of the same scenario, as PNG"};
  std::string output = "figures";
  app.add_option("--output", output, "output directory (created when missing)");
  CLI11_PARSE(app, argc, argv);

  try {
    const Scenario scenario = parse_scenario(parse_json_text(default_scenario_json(), "(embedded default scenario)"));
    const PlanReport paper = plan_scenario(scenario, {PlanMode::paper, {}});
    const PlanReport optimal = plan_scenario(scenario, {PlanMode::optimal, {}});

    PlanOutputs outputs;
    for (const PaperFigure& f : kFigures) {
      const auto stage = std::find_if(paper.stages.begin(), paper.stages.end(),
                                      [&](const StageReport& s) { return s.name == f.stage; });
      if (stage == paper.stages.end()) throw std::runtime_error(std::string("paper mode recorded no stage ") + f.stage);
      figures::SceneOptions options;
      options.title = f.title;
      options.offsets = f.offsets;
      options.closest_approach = f.offsets;
      for (const char* length : f.paper_lengths) options.legend_notes.push_back(std::string("(paper ") + length + ")");
      outputs.files.emplace_back(f.file, render::encode_png(figures::draw_scene(scenario, stage->uavs, options).image));
    }

    figures::SceneOptions options;
    char title[160];
    std::snprintf(title, sizeof title, "optimal mode: common length %.2f (paper 42.57, our paper pipeline %.2f)",
                  optimal.common_length.value_or(0), paper.common_length.value_or(0));
    options.title = title;
    options.separation = figures::separation_mark(optimal);
    outputs.files.emplace_back("optimal.png", render::encode_png(figures::draw_scene(scenario, optimal.uavs, options).image));
    outputs.files.emplace_back("optimal_profiles.png",
                               render::encode_png(figures::draw_profiles(scenario, optimal.uavs, title).image));
    write_outputs(output, outputs);
    for (const auto& [name, bytes] : outputs.files) std::printf("%s/%s\n", output.c_str(), name.c_str());
    return paper.status == "solved" && optimal.status == "solved" ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "paper_figures: " << e.what() << "\n";
    return 3;
  }
}
