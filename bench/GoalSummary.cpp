#include "GoalSummary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <tuple>

#include "PeerRatio.h"

namespace diaphane::bench {
namespace {

using Group = std::vector<const BenchRecord*>;

std::vector<const BenchRecord*> ofMethod(const Group& group, const std::string& method) {
  std::vector<const BenchRecord*> chosen;
  for (const BenchRecord* r : group) {
    if (r->method == method) chosen.push_back(r);
  }
  std::sort(chosen.begin(), chosen.end(),
            [](const BenchRecord* a, const BenchRecord* b) { return a->medianMs < b->medianMs; });
  return chosen;
}

std::string fixed(double value, int decimals, const char* sign = "") {
  char text[48];
  std::snprintf(text, sizeof text, *sign == '+' ? "%+.*f" : "%.*f", decimals, value);
  return text;
}

// The lowest and highest of the values added.
struct Span {
  double low = INFINITY;
  double high = -INFINITY;

  void add(double value) {
    low = std::min(low, value);
    high = std::max(high, value);
  }
  [[nodiscard]] bool empty() const { return !std::isfinite(low); }
  [[nodiscard]] std::string times() const { return fixed(low, 1) + "× – " + fixed(high, 1) + "×"; }
};

// For each VTK point, the ratio VTK time / our fastest time at no more error, repetition by
// repetition (PeerRatio): min – max of its medians over the points, and in brackets the lowest
// and highest single repetition, which is how far one run's number can be trusted.
std::string speedAgainst(const Group& group, const std::string& peer,
                         const std::string& method = "diaphane") {
  const auto ours = ofMethod(group, method);
  Span medians;
  Span repetitions;
  int unmatched = 0;
  for (const BenchRecord* theirs : ofMethod(group, peer)) {
    const auto match = std::find_if(ours.begin(), ours.end(), [&](const BenchRecord* r) {
      return r->rmseLsb <= theirs->rmseLsb;
    });
    const std::optional<TimingSummary> ratio =
        match == ours.end() ? std::nullopt : PeerRatio::of(*theirs, **match);
    if (!ratio) {
      unmatched += match == ours.end() ? 1 : 0;
      continue;
    }
    medians.add(ratio->median);
    repetitions.add(ratio->min);
    repetitions.add(ratio->max);
  }
  if (medians.empty()) return unmatched > 0 ? "no point of ours as accurate" : "–";
  std::string text = medians.times() + " [" + repetitions.times() + "]";
  if (unmatched > 0) text += " (" + std::to_string(unmatched) + " more accurate than all of ours)";
  return text;
}

std::size_t repetitionsOf(const std::vector<BenchRecord>& records) {
  std::size_t most = 0;
  for (const BenchRecord& r : records) most = std::max(most, r.repetitionMs.size());
  return most;
}

// Paper PSNR at `ms`, interpolated in log time between its two neighbours.
std::optional<double> paperPsnrAt(const std::vector<const BenchRecord*>& paper, double ms) {
  for (std::size_t i = 1; i < paper.size(); ++i) {
    const BenchRecord* a = paper[i - 1];
    const BenchRecord* b = paper[i];
    if (ms < a->medianMs || ms > b->medianMs || !std::isfinite(a->psnrDb) ||
        !std::isfinite(b->psnrDb))
      continue;
    const double span = std::log(b->medianMs) - std::log(a->medianMs);
    const double t = span > 0.0 ? (std::log(ms) - std::log(a->medianMs)) / span : 0.0;
    return a->psnrDb + t * (b->psnrDb - a->psnrDb);
  }
  return std::nullopt;
}

std::string gainOverPaper(const Group& group) {
  const auto paper = ofMethod(group, "paper");
  double lowest = INFINITY;
  double highest = -INFINITY;
  for (const BenchRecord* ours : ofMethod(group, "diaphane")) {
    const auto theirs = paperPsnrAt(paper, ours->medianMs);
    if (!theirs || !std::isfinite(ours->psnrDb)) continue;
    lowest = std::min(lowest, ours->psnrDb - *theirs);
    highest = std::max(highest, ours->psnrDb - *theirs);
  }
  if (!std::isfinite(lowest)) return "times do not overlap";
  return fixed(lowest, 1, "+") + " to " + fixed(highest, 1, "+") + " dB";
}

std::string order(const Group& group, const std::string& method) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const BenchRecord* r : ofMethod(group, method)) {
    if (r->rmseLsb <= 0.0) continue;
    const double x = std::log(r->stepMm);
    const double y = std::log(r->rmseLsb);
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
  }
  if (n < 2 || n * sxx - sx * sx <= 0.0) return "–";
  return fixed((n * sxy - sx * sy) / (n * sxx - sx * sx), 2);
}

std::vector<const BenchRecord*> bySamples(const Group& group, const std::string& method) {
  std::vector<const BenchRecord*> chosen = ofMethod(group, method);
  std::sort(chosen.begin(), chosen.end(),
            [](const BenchRecord* a, const BenchRecord* b) { return a->samples < b->samples; });
  return chosen;
}

// The midpoint rule's samples for `rmse`, in log-log between the first two consecutive points
// (by samples) whose errors bracket it; none outside the measured errors.
std::optional<double> midpointSamplesFor(const std::vector<const BenchRecord*>& midpoint,
                                         double rmse) {
  for (std::size_t i = 1; i < midpoint.size(); ++i) {
    const BenchRecord* a = midpoint[i - 1];
    const BenchRecord* b = midpoint[i];
    if (a->rmseLsb <= 0.0 || b->rmseLsb <= 0.0) continue;
    if (rmse > std::max(a->rmseLsb, b->rmseLsb) || rmse < std::min(a->rmseLsb, b->rmseLsb))
      continue;
    const double span = std::log(b->rmseLsb) - std::log(a->rmseLsb);
    const double t = span != 0.0 ? (std::log(rmse) - std::log(a->rmseLsb)) / span : 0.0;
    return std::exp(std::log(a->samples) + t * (std::log(b->samples) - std::log(a->samples)));
  }
  return std::nullopt;
}

// Over the pre-integrated points: the midpoint rule's samples at equal RMSE over ours, min – max
// and at the coarsest point; points more accurate than every midpoint point are counted.
std::string samplesSaved(const Group& group) {
  const auto midpoint = bySamples(group, "diaphane");
  Span ratios;
  std::string coarsest;
  int beyond = 0;
  for (const BenchRecord* r : bySamples(group, "preintegrated")) {
    const std::optional<double> needed = midpointSamplesFor(midpoint, r->rmseLsb);
    if (!needed) {
      bool belowAll = !midpoint.empty();
      for (const BenchRecord* m : midpoint) belowAll = belowAll && r->rmseLsb < m->rmseLsb;
      beyond += belowAll ? 1 : 0;
      continue;
    }
    ratios.add(*needed / r->samples);
    if (coarsest.empty())
      coarsest = std::to_string(r->samples) + ": " + fixed(*needed / r->samples, 1) + "×";
  }
  if (ratios.empty()) return beyond > 0 ? "more accurate than every midpoint point" : "–";
  std::string text = ratios.times() + " (at " + coarsest + ")";
  if (beyond > 0)
    text += ", " + std::to_string(beyond) + " more accurate than every midpoint point";
  return text;
}

}  // namespace

std::string GoalSummary::markdown(const std::vector<BenchRecord>& records) {
  std::map<std::tuple<std::string, int, int>, Group> groups;
  std::vector<std::tuple<std::string, int, int>> order_;
  for (const BenchRecord& r : records) {
    const auto key = std::make_tuple(r.scene, r.width, r.height);
    if (groups[key].empty()) order_.push_back(key);
    groups[key].push_back(&r);
  }
  std::string text =
      "\n## Goals\n\nSpeed-up: VTK's time over our fastest time at no more RMSE, the median over " +
      std::to_string(repetitionsOf(records)) +
      " repetitions (each interleaving the methods frame by frame), min – max over VTK's points; "
      "in brackets the lowest and highest single repetition. Gain over the paper: our PSNR minus "
      "the paper variant's at our frame time. Order: slope of log RMSE against log step "
      "(ours, midpoint rule; pre-integration's). Pre-integration: the midpoint rule's samples at "
      "equal RMSE over pre-integration's (log-log interpolation), min – max over its points and at "
      "the coarsest one. With mesh levels: the same speed-up for diaphane-lod, ours with the "
      "meshes' levels of detail at half a pixel, its error measured the same way.\n\n"
      "| scene | size | vs vtk-ddp-4 | vs vtk-ddp-20 | vs vtk-ddp-4, with mesh levels | vs paper "
      "at equal time | order | order, pre-integrated | samples saved by pre-integration |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& key : order_) {
    const Group& group = groups[key];
    text += "| " + std::get<0>(key) + " | " + std::to_string(std::get<1>(key)) + "×" +
            std::to_string(std::get<2>(key)) + " | " + speedAgainst(group, "vtk-ddp-4") + " | " +
            speedAgainst(group, "vtk-ddp-20") + " | " +
            speedAgainst(group, "vtk-ddp-4", "diaphane-lod") + " | " + gainOverPaper(group) +
            " | " + order(group, "diaphane") + " | " + order(group, "preintegrated") + " | " +
            samplesSaved(group) + " |\n";
  }
  return text;
}

}  // namespace diaphane::bench
