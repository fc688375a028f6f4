// Static equilibrium analysis with COIN-OR Clp (core/sea/clp_backend.h: loaded when the first
// LP is solved).
//
// The LP of a set C of dynamic objects: at every vertex of every contact region with an end in
// C, a force in the linearised (4-sided, inscribed) friction pyramid, f = sum_e beta_e
// (n + mu t_e), beta_e >= 0, pushing the object on the normal's side away from the other.
// Each object of C has 6 balance rows (force over its weight, torque about its centre of mass
// over weight times bounding radius) with an L1 slack pair per row; the objective is the sum
// of slacks. C is every dynamic object for the rest LP and for the removals (warm re-solves,
// see SceneLp). Large scenes first try a local C around the removed object, whose contacts
// with dynamic objects outside C keep the forces of the rest solution (so objects outside C
// stay balanced); it can only show that nothing falls (see SettlesLocally). Contacts with
// static objects are always free.
//
// This file: the samples, running them (core/parallel.h) and aggregating their removals into
// edges. The parts: core/sea/clp_backend (Clp), wrench_lp (the LP), removal (one sample).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>

#include "core/check.h"
#include "core/format.h"
#include "core/parallel.h"
#include "core/sea.h"
#include "core/sea/removal.h"
#include "core/sea/wrench_lp.h"
#include "core/ud.h"

namespace supportbench {
namespace {

using namespace sea_internal;

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

}  // namespace

void SeaOptions::Validate() const {
  ThrowUnless(std::isfinite(mu_min) && mu_min >= 0, "sea options: mu_min", "finite and >= 0",
              mu_min);
  ThrowUnless(std::isfinite(mu_max) && mu_max >= mu_min, "sea options: mu_max",
              ">= mu_min = " + ExactNumber(mu_min), mu_max);
  ThrowUnless(std::isfinite(mu_nominal) && mu_nominal >= mu_min && mu_nominal <= mu_max,
              "sea options: mu_nominal",
              "in [mu_min, mu_max] = [" + ExactNumber(mu_min) + ", " + ExactNumber(mu_max) + "]",
              mu_nominal);
  ThrowUnless(com_directions >= 0 && com_directions <= 64, "sea options: com_directions",
              "in [0, 64]", com_directions);
  ThrowUnless(std::isfinite(com_fraction) && com_fraction >= 0 && com_fraction <= 1,
              "sea options: com_fraction", "in [0, 1]", com_fraction);
  ThrowUnless(local_widenings >= 0, "sea options: local_widenings", ">= 0", local_widenings);
  ThrowUnless(lp_iteration_limit >= 0, "sea options: lp_iteration_limit", ">= 0",
              lp_iteration_limit);
  ThrowUnless(std::isfinite(slack_tolerance) && slack_tolerance > 0, "sea options: slack_tolerance",
              "finite and > 0", slack_tolerance);
  ThrowUnless(threads >= 0 && threads <= 1024, "sea options: threads", "in [0, 1024]", threads);
  regions.Validate();
}

std::vector<SeaSample> SeaSamples(const SeaOptions& options, const Eigen::Vector3d& gravity_W) {
  std::vector<SeaSample> out;
  out.push_back({"nominal", options.mu_nominal, false, Eigen::Vector3d::Zero()});
  out.push_back({"mu=" + Num(options.mu_min), options.mu_min, false, Eigen::Vector3d::Zero()});
  out.push_back({"mu=" + Num(options.mu_max), options.mu_max, false, Eigen::Vector3d::Zero()});
  Eigen::Vector3d u, v;
  GroundAxes(gravity_W, &u, &v);
  // cos and sin are exactly 0 where they should be (90 deg: cos is 6e-17 in floating point),
  // so that a shift along a box's face normal reaches the face centre, not a corner.
  const auto exact = [](double c) { return std::abs(c) < 1e-12 ? 0.0 : c; };
  for (int k = 0; k < options.com_directions; ++k) {
    const double phi = 2 * M_PI * k / options.com_directions;
    out.push_back({"com+" + Num(360.0 * k / options.com_directions) + "deg", options.mu_nominal,
                   true, exact(std::cos(phi)) * u + exact(std::sin(phi)) * v});
  }
  return out;
}

namespace {

// With a time limit, after the nominal sample (run alone, from `started`): refuses the
// analysis (DeadlineExceeded) when the other samples, in waves of `threads` that each take
// what the nominal one took, would end past the deadline. An estimate: samples differ.
void RefuseIfTooSlow(const Deadline& deadline, Deadline::Clock::time_point started, size_t count,
                     size_t threads) {
  if (!deadline.limited() || count < 2) return;
  const double nominal_s = std::chrono::duration<double>(Deadline::Clock::now() - started).count();
  const size_t waves = (count - 1 + threads - 1) / threads;
  const double more_s = nominal_s * static_cast<double>(waves);
  if (more_s <= deadline.Remaining_s()) return;
  throw DeadlineExceeded(
      deadline, "1 of " + std::to_string(count) + " samples (the nominal one, in " +
                    Num(nominal_s) + " s), refused: the other " + std::to_string(count - 1) +
                    " would need about " + Num(more_s) + " s more on " + std::to_string(threads) +
                    " thread(s), and " + Num(deadline.Remaining_s()) + " s are left");
}

// Throws DeadlineExceeded naming the samples that finished and where each stopped one was.
[[noreturn]] void ThrowStopped(const Deadline& deadline, const std::vector<SeaSample>& samples,
                               const std::vector<SampleOutcome>& outcomes,
                               const std::vector<std::string>& stopped) {
  int finished = 0;
  std::string where;
  for (size_t s = 0; s < samples.size(); ++s) {
    finished += outcomes[s].ok ? 1 : 0;
    if (stopped[s].empty()) continue;
    where += (where.empty() ? "" : ", ") + std::string("sample ") + samples[s].name + " after " +
             stopped[s];
  }
  throw DeadlineExceeded(deadline, std::to_string(finished) + " of " +
                                       std::to_string(samples.size()) + " samples (" + where + ")");
}

// Every sample's outcome and its LP work, by sample index.
struct SampleRuns {
  std::vector<SampleOutcome> outcomes;  // "not run" (ok = false) for samples never started
  std::vector<LpWork> work;
};

// Every sample's outcome and LP work, on up to options.threads threads (0: all cores). The
// nominal sample (index 0) runs first, and its rest basis starts every other sample's rest
// LP (the LPs share their shape). The start is part of what the analysis computes: on
// degenerate scenes (brick grids) the slack LP has several optima and the start basis picks
// one, so a fixed start makes each outcome the same whatever thread runs it, in any order. Samples
// are taken in index order and, after a failed one, no later sample is started: every sample before
// the first failure has its outcome. An exception is rethrown when no sample before it failed.
SampleRuns RunSamples(const Scene& scene, const Model& m, const std::vector<SeaSample>& samples,
                      const SeaOptions& options, bool local_first,
                      const std::vector<std::vector<int>>& neighbours) {
  const size_t count = samples.size();
  SampleOutcome not_run;
  not_run.ok = false;
  not_run.status = "not run";
  SampleRuns runs{std::vector<SampleOutcome>(count, not_run), std::vector<LpWork>(count)};
  for (LpWork& w : runs.work) w.deadline = options.deadline;
  std::vector<std::exception_ptr> errors(count);
  std::vector<std::string> stopped(count);  // a sample's DeadlineExceeded::finished()
  std::vector<unsigned char> nominal_basis;
  const auto run = [&](size_t s, const std::vector<unsigned char>& start,
                       std::vector<unsigned char>* rest_basis) {
    try {
      const Params prm = MakeParams(m, samples[s], options.com_fraction);
      runs.outcomes[s] = AnalyzeSample(scene, m, prm, options, local_first, neighbours, start,
                                       rest_basis, &runs.work[s]);
    } catch (const DeadlineExceeded& e) {
      stopped[s] = e.finished();
    } catch (...) {
      errors[s] = std::current_exception();
    }
    return runs.outcomes[s].ok;
  };
  const auto started = Deadline::Clock::now();
  const bool nominal_ok = count > 0 && run(0, {}, &nominal_basis);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const size_t threads =
      count < 2
          ? 1
          : std::min(count - 1, static_cast<size_t>(options.threads > 0 ? options.threads : cores));
  if (nominal_ok) RefuseIfTooSlow(options.deadline, started, count, threads);
  // After a failed sample no later one is started (ParallelFor's stop).
  if (nominal_ok) {
    ParallelFor(1, count, static_cast<int>(threads),
                [&](std::size_t s) { return run(s, nominal_basis, nullptr); });
  }
  for (size_t s = 0; s < count; ++s) {
    if (errors[s]) std::rethrow_exception(errors[s]);
    if (!stopped[s].empty()) ThrowStopped(options.deadline, samples, runs.outcomes, stopped);
    if (!runs.outcomes[s].ok) break;
  }
  return runs;
}

}  // namespace

SeaAnalysis AnalyzeEquilibrium(const Scene& scene, const std::vector<Contact>& contacts,
                               const SeaOptions& options) {
  options.Validate();
  const double g = scene.gravity_W.norm();
  if (!std::isfinite(g) || !(g > 0))
    throw std::invalid_argument("gravity must be finite and non-zero");
  SeaAnalysis out;
  out.regions = ComputeContactRegions(scene, contacts, options.regions);
  for (const ContactRegion& r : out.regions) {
    if (!r.warning.empty()) {
      out.warnings.push_back(scene.objects[r.a].id + "-" + scene.objects[r.b].id + ": " +
                             r.warning);
    }
  }
  out.samples = SeaSamples(options, scene.gravity_W);
  Model m = BuildModel(scene, out.regions);
  m.grounded_at_rest = GroundedMask(m, std::vector<char>(m.bodies.size(), 0));
  const int n = static_cast<int>(m.bodies.size());
  const std::vector<std::vector<int>> neighbours = DynamicNeighbours(m);
  const int dynamic = static_cast<int>(
      std::count_if(m.bodies.begin(), m.bodies.end(), [](const Body& b) { return b.dynamic; }));
  const bool local_first = dynamic > options.local_test_above_objects;
  out.removals.resize(n);
  for (int a = 0; a < n; ++a) out.removals[a].removed = a;
  out.object_slack.assign(n, 0);

  const SampleRuns runs = RunSamples(scene, m, out.samples, options, local_first, neighbours);
  std::map<std::pair<int, int>, int> held;  // (removed, fallen) -> samples it held in
  for (size_t s = 0; s < out.samples.size(); ++s) {
    const SampleOutcome& sample = runs.outcomes[s];
    out.lp_solves += runs.work[s].solves;
    out.lp_iterations += runs.work[s].iterations;
    out.local_settled += runs.work[s].local_settled;
    if (!sample.ok) {
      out.failed = true;
      out.lp_status = "sample " + out.samples[s].name + ", " + sample.status;
      return out;
    }
    if (s == 0) out.object_slack = sample.rest_slack;
    for (int a = 0; a < n; ++a) {
      const std::vector<char>& fell = sample.fell[a];
      if (fell.empty()) continue;
      for (int b : neighbours[a]) {
        if (fell[b]) ++held[{a, b}];
      }
      if (s != 0) continue;
      for (int i = 0; i < n; ++i) {
        if (fell[i]) out.removals[a].falls.push_back(i);
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    if (out.object_slack[i] > options.slack_tolerance) {
      out.warnings.push_back(scene.objects[i].id +
                             ": cannot balance under the nominal model (slack " +
                             Num(out.object_slack[i]) + "); judged against that slack");
    }
  }
  for (const auto& [pair, count] : held) {
    out.edges.push_back({pair.first, pair.second, count, static_cast<int>(out.samples.size())});
  }
  return out;
}

SupportGraph SeaGraph(const Scene& scene, const SeaAnalysis& analysis, bool certain_only) {
  std::vector<std::string> ids;
  for (const Object& o : scene.objects) ids.push_back(o.id);
  SupportGraph graph(ids);
  if (analysis.failed) return graph;
  for (const SeaEdgeSamples& e : analysis.edges) {
    if (scene.objects[e.to].is_static) continue;
    const bool certain = e.held == e.samples;
    if (certain_only && !certain) continue;
    graph.AddEdge(e.from, e.to, certain ? EdgeKind::kCertain : EdgeKind::kUncertain);
  }
  return graph;
}

}  // namespace supportbench
