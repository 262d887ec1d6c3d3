// figure_recorder.cpp — the process-wide figure record (rlw/conformance/figure_recorder.hpp).
#include "rlw/conformance/figure_recorder.hpp"

#include <utility>

#include <gtest/gtest.h>

namespace rlw::conformance {

FigureRecorder& FigureRecorder::instance() {
  static FigureRecorder recorder;
  return recorder;
}

void FigureRecorder::recordFigure(const std::string& test_id, const Figure& figure) {
  const std::lock_guard lock(mutex_);
  figures_[test_id].push_back(figure);
}

void FigureRecorder::recordSeries(const std::string& test_id, const Series& series) {
  Series kept = downsampled(series);
  const std::lock_guard lock(mutex_);
  series_[test_id].push_back(std::move(kept));
}

void FigureRecorder::recordAdapter(const std::string& test_id, const AdapterReport& adapter) {
  const std::lock_guard lock(mutex_);
  adapters_[test_id] = adapter;
}

void FigureRecorder::recordSensor(const std::string& test_id, const SensorReport& sensor) {
  const std::lock_guard lock(mutex_);
  sensors_[test_id] = sensor;
}

std::vector<Figure> FigureRecorder::figures(const std::string& test_id) const {
  const std::lock_guard lock(mutex_);
  const auto it = figures_.find(test_id);
  return it == figures_.end() ? std::vector<Figure>{} : it->second;
}

std::vector<Series> FigureRecorder::series(const std::string& test_id) const {
  const std::lock_guard lock(mutex_);
  const auto it = series_.find(test_id);
  return it == series_.end() ? std::vector<Series>{} : it->second;
}

std::optional<AdapterReport> FigureRecorder::adapter(const std::string& test_id) const {
  const std::lock_guard lock(mutex_);
  const auto it = adapters_.find(test_id);
  if (it == adapters_.end()) return std::nullopt;
  return it->second;
}

std::optional<SensorReport> FigureRecorder::sensor(const std::string& test_id) const {
  const std::lock_guard lock(mutex_);
  const auto it = sensors_.find(test_id);
  if (it == sensors_.end()) return std::nullopt;
  return it->second;
}

void FigureRecorder::clear() {
  const std::lock_guard lock(mutex_);
  figures_.clear();
  series_.clear();
  adapters_.clear();
  sensors_.clear();
}

std::string currentTestId() {
  const testing::TestInfo* test = testing::UnitTest::GetInstance()->current_test_info();
  if (test == nullptr) return {};
  return std::string(test->test_suite_name()) + "." + test->name();
}

void recordFigure(const Figure& figure) {
  testing::Test::RecordProperty(figure.name, testing::PrintToString(figure.value));
  if (figure.threshold) {
    testing::Test::RecordProperty("threshold_" + figure.name, testing::PrintToString(*figure.threshold));
  }
  FigureRecorder::instance().recordFigure(currentTestId(), figure);
}

void recordSeries(const Series& series) { FigureRecorder::instance().recordSeries(currentTestId(), series); }

}  // namespace rlw::conformance
