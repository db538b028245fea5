#include "deck_landing/vision/detector_eval.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <utility>

#include <opencv2/imgcodecs.hpp>

namespace deck_landing {
namespace vision {

namespace {
// One CSV record's fields; a quoted field may hold commas and "" for a quote.
std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

double number(const std::string& text, const std::string& where) {
  try {
    size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size() && std::isfinite(value))
      return value;
  } catch (const std::exception&) {
  }
  throw std::runtime_error(where + ": '" + text + "' is not a number");
}

HLabel parseLabel(const std::vector<std::string>& fields, const std::map<std::string, int>& column,
                  const std::string& where) {
  const auto field = [&](const char* name) -> std::string {
    const int index = column.at(name);
    return index < static_cast<int>(fields.size()) ? fields[index] : std::string();
  };
  HLabel label;
  label.file = field("file");
  label.source = field("source_repo");
  const std::string visible = field("h_visible");
  if (visible == "yes")
    label.visibility = HVisibility::kYes;
  else if (visible == "partial")
    label.visibility = HVisibility::kPartial;
  else if (visible == "no")
    label.visibility = HVisibility::kNo;
  else
    throw std::runtime_error(where + ": h_visible must be yes, partial or no, not '" + visible +
                             "'");
  if (label.visibility != HVisibility::kNo) {
    label.centre_u_px = number(field("center_u"), where + " center_u");
    label.centre_v_px = number(field("center_v"), where + " center_v");
    label.height_px = number(field("h_height_px"), where + " h_height_px");
    if (column.count("h_angle_deg") && !field("h_angle_deg").empty())
      label.angle_deg = number(field("h_angle_deg"), where + " h_angle_deg");
  }
  label.synthetic = column.count("synthetic") && field("synthetic") == "yes";
  if (label.file.empty())
    throw std::runtime_error(where + ": empty file name");
  return label;
}

double medianOf(std::vector<double> values) { return percentile(std::move(values), 0.5); }
}  // namespace

std::vector<HLabel> readHLabels(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("cannot read the label file '" + path + "'");
  std::string line;
  if (!std::getline(in, line))
    throw std::runtime_error("the label file '" + path + "' is empty");
  std::map<std::string, int> column;
  const std::vector<std::string> header = splitCsvLine(line);
  for (int i = 0; i < static_cast<int>(header.size()); ++i)
    column[header[i]] = i;
  for (const char* needed :
       {"file", "source_repo", "h_visible", "center_u", "center_v", "h_height_px"}) {
    if (!column.count(needed))
      throw std::runtime_error("the label file '" + path + "' has no column '" + needed + "'");
  }
  std::vector<HLabel> labels;
  for (int number_of_line = 2; std::getline(in, line); ++number_of_line) {
    if (line.empty() || line == "\r")
      continue;
    labels.push_back(parseLabel(splitCsvLine(line), column,
                                path + " line " + std::to_string(number_of_line)));
  }
  return labels;
}

double centreTolerancePx(const HLabel& label) { return std::max(8.0, 0.25 * label.height_px); }

double percentile(std::vector<double> values, double fraction) {
  if (values.empty())
    return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(fraction * static_cast<double>(values.size()));
  const size_t index = static_cast<size_t>(std::max(1.0, rank)) - 1;
  return values[std::min(index, values.size() - 1)];
}

std::vector<HOutcome> evaluateH(HSignDetector* detector, const std::vector<HLabel>& labels,
                                const std::string& image_dir) {
  std::vector<HOutcome> outcomes;
  HSignResult result;
  for (const HLabel& label : labels) {
    HOutcome outcome;
    outcome.label = label;
    const cv::Mat image = cv::imread(image_dir + "/" + label.file, cv::IMREAD_COLOR);
    if (image.empty()) {
      outcome.read = false;
      outcomes.push_back(outcome);
      continue;
    }
    const auto start = std::chrono::steady_clock::now();
    outcome.found = detector->detectFullFrame(image, &result);  // unrelated images: no track
    outcome.time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (outcome.found && label.visibility != HVisibility::kNo) {
      outcome.centre_error_px =
          std::hypot(result.u_px - label.centre_u_px, result.v_px - label.centre_v_px);
      outcome.correct = outcome.centre_error_px <= centreTolerancePx(label);
    }
    outcomes.push_back(outcome);
  }
  return outcomes;
}

HFigures summarise(const std::vector<HOutcome>& outcomes) {
  HFigures f;
  std::vector<double> errors, times;
  int detections = 0, correct = 0;
  for (const HOutcome& o : outcomes) {
    ++f.images;
    const HVisibility v = o.label.visibility;
    f.positives += v == HVisibility::kYes;
    f.partials += v == HVisibility::kPartial;
    f.negatives += v == HVisibility::kNo;
    if (!o.read) {
      ++f.unreadable;
      if (v == HVisibility::kYes)
        f.misses.push_back(o.label.file);
      continue;
    }
    times.push_back(o.time_ms);
    detections += o.found;
    correct += o.correct;
    if (v == HVisibility::kYes && o.found)
      errors.push_back(o.centre_error_px);
    if (v == HVisibility::kYes && o.correct)
      ++f.hits;
    else if (v == HVisibility::kYes)
      f.misses.push_back(o.label.file);
    if (v == HVisibility::kPartial && o.correct)
      ++f.partial_hits;
    if (o.found && !o.correct) {
      ++f.false_positives;
      f.false_detections.push_back(o.label.file);
    }
  }
  f.recall = f.positives > 0 ? static_cast<double>(f.hits) / f.positives : 0.0;
  f.precision = detections > 0 ? static_cast<double>(correct) / detections : 1.0;
  f.centre_median_px = medianOf(errors);
  f.centre_p95_px = percentile(errors, 0.95);
  f.time_median_ms = medianOf(times);
  return f;
}

std::map<std::string, HFigures> summariseBySource(const std::vector<HOutcome>& outcomes) {
  std::map<std::string, std::vector<HOutcome>> by_source;
  for (const HOutcome& o : outcomes)
    by_source[o.label.source].push_back(o);
  std::map<std::string, HFigures> figures;
  for (const auto& [source, list] : by_source)
    figures[source] = summarise(list);
  return figures;
}

}  // namespace vision
}  // namespace deck_landing
