#include "ResultWriter.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

namespace diaphane::bench {
namespace {

// JSON has no infinity: identical images (infinite PSNR) are written as null.
nlohmann::json finiteOrNull(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json();
}

std::string number(double value, int decimals) {
  if (!std::isfinite(value)) return value > 0 ? "inf" : "–";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

void addRatio(nlohmann::json& point, const std::string& prefix,
              const std::optional<TimingSummary>& ratio) {
  point[prefix + "_median"] = ratio ? nlohmann::json(ratio->median) : nlohmann::json();
  point[prefix + "_min"] = ratio ? nlohmann::json(ratio->min) : nlohmann::json();
  point[prefix + "_max"] = ratio ? nlohmann::json(ratio->max) : nlohmann::json();
}

std::string csvRatio(const std::optional<TimingSummary>& ratio) {
  if (!ratio) return ",,";
  return std::to_string(ratio->median) + ',' + std::to_string(ratio->min) + ',' +
         std::to_string(ratio->max);
}

// "1.9× (1.8–2.0)": the median over the repetitions and their spread; "–" where none.
std::string markdownRatio(const std::optional<TimingSummary>& ratio) {
  if (!ratio) return "–";
  return number(ratio->median, 2) + "× (" + number(ratio->min, 2) + "–" + number(ratio->max, 2) +
         ")";
}

nlohmann::json jsonOf(const BenchRecord& r) {
  nlohmann::json point{{"scene", r.scene},
                       {"method", r.method},
                       {"width", r.width},
                       {"height", r.height},
                       {"step_mm", r.stepMm},
                       {"samples", r.samples},
                       {"median_ms", r.medianMs},
                       {"gpu_ms", r.gpuMs >= 0.0 ? nlohmann::json(r.gpuMs) : nlohmann::json()},
                       {"rmse_lsb", r.rmseLsb},
                       {"psnr_db", finiteOrNull(r.psnrDb)},
                       {"max_lsb", r.maxLsb},
                       {"p999_lsb", r.p999Lsb},
                       {"over_1_lsb_percent", r.over1Percent},
                       {"node_bytes", r.nodeBytes},
                       {"texture_bytes", r.textureBytes},
                       {"reference_pixels", r.referencePixels},
                       {"repeats", r.repetitionMs.size()},
                       {"repetition_ms", r.repetitionMs}};
  addRatio(point, "ratio_vs_vtk4", r.ratioVsVtk4);
  addRatio(point, "ratio_vs_vtk20", r.ratioVsVtk20);
  return point;
}

std::string markdownRow(const BenchRecord& r) {
  return "| " + r.method + " | " + std::to_string(r.width) + "×" + std::to_string(r.height) +
         " | " + std::to_string(r.samples) + " | " + number(r.stepMm, 3) + " | " +
         number(r.medianMs, 1) + " | " + (r.gpuMs >= 0.0 ? number(r.gpuMs, 1) : "–") + " | " +
         markdownRatio(r.ratioVsVtk4) + " | " + markdownRatio(r.ratioVsVtk20) + " | " +
         number(r.rmseLsb, 2) + " | " + number(r.psnrDb, 1) + " | " + std::to_string(r.maxLsb) +
         " | " + std::to_string(r.p999Lsb) + " | " + number(r.over1Percent, 2) + " % | " +
         number(static_cast<double>(r.nodeBytes) / (1 << 20), 1) + " | " +
         std::to_string(r.referencePixels) + " |\n";
}

}  // namespace

bool ResultWriter::writeJson(const std::string& path, const MachineInfo& machine,
                             const std::vector<BenchRecord>& records) {
  nlohmann::json points = nlohmann::json::array();
  for (const BenchRecord& r : records) points.push_back(jsonOf(r));
  const nlohmann::json document{
      {"machine", {{"gl", machine.gl}, {"cpu", machine.cpu}, {"date", machine.date}}},
      {"results", points}};
  std::ofstream out(path);
  out << document.dump(2) << '\n';
  return static_cast<bool>(out);
}

bool ResultWriter::writeCsv(const std::string& path, const std::vector<BenchRecord>& records) {
  std::ofstream out(path);
  out << "scene,method,width,height,step_mm,samples,median_ms,gpu_ms,rmse_lsb,psnr_db,max_lsb,p999_"
         "lsb,"
         "over_1_lsb_percent,node_bytes,texture_bytes,reference_pixels,repeats,"
         "ratio_vs_vtk4_median,ratio_vs_vtk4_min,ratio_vs_vtk4_max,ratio_vs_vtk20_median,"
         "ratio_vs_vtk20_min,ratio_vs_vtk20_max\n";
  for (const BenchRecord& r : records) {
    out << r.scene << ',' << r.method << ',' << r.width << ',' << r.height << ',' << r.stepMm << ','
        << r.samples << ',' << r.medianMs << ',' << (r.gpuMs >= 0.0 ? std::to_string(r.gpuMs) : "")
        << ',' << r.rmseLsb << ',' << (std::isfinite(r.psnrDb) ? std::to_string(r.psnrDb) : "inf")
        << ',' << r.maxLsb << ',' << r.p999Lsb << ',' << r.over1Percent << ',' << r.nodeBytes << ','
        << r.textureBytes << ',' << r.referencePixels << ',' << r.repetitionMs.size() << ','
        << csvRatio(r.ratioVsVtk4) << ',' << csvRatio(r.ratioVsVtk20) << '\n';
  }
  return static_cast<bool>(out);
}

std::string ResultWriter::markdown(const std::vector<BenchRecord>& records) {
  std::map<std::string, std::vector<const BenchRecord*>> byScene;
  std::vector<std::string> order;
  for (const BenchRecord& r : records) {
    if (byScene[r.scene].empty()) order.push_back(r.scene);
    byScene[r.scene].push_back(&r);
  }
  std::string text;
  for (const std::string& scene : order) {
    text += "\n### " + scene +
            "\n\nvtk-ddp-4 / ours, vtk-ddp-20 / ours: VTK's time over ours at the same step, "
            "the median over the repetitions (min–max).\n\n| method | size | samples | step mm | "
            "median ms | GPU ms | vtk-ddp-4 / ours | vtk-ddp-20 / ours | RMSE | PSNR dB | max | "
            "p99.9 | > 1 LSB | node MiB | reference px "
            "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const BenchRecord* r : byScene[scene]) text += markdownRow(*r);
  }
  return text;
}

}  // namespace diaphane::bench
