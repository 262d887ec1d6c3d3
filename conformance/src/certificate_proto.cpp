// certificate_proto.cpp — the report's protobuf form (certificate_proto.hpp).
#include "certificate_proto.hpp"

#include <algorithm>
#include <vector>

namespace rlw::conformance {
namespace {

Verdict verdictFromString(const std::string& text) {
  if (text == toString(Verdict::kPass)) return Verdict::kPass;
  if (text == toString(Verdict::kNotVerified)) return Verdict::kNotVerified;
  return Verdict::kFail;
}

}  // namespace

proto::Certificate toProto(const ConformanceReport& report) {
  proto::Certificate c;
  c.set_suite_version(report.suite_version);
  c.set_sdk_version(report.sdk_version);
  c.set_git_revision(report.git_revision);
  c.set_date_utc(report.date_utc);
  c.set_machine(report.machine);
  for (const AdapterReport& a : report.adapters) {
    proto::Adapter* out = c.add_adapters();
    out->set_name(a.name);
    out->set_robot(a.robot);
    out->set_reported_name(a.reported_name);
    out->set_version(a.version);
    out->set_robot_model(a.robot_model);
  }
  for (const SensorReport& sensor : report.sensors) {
    proto::Sensor* out = c.add_sensors();
    out->set_name(sensor.name);
    out->set_reported_name(sensor.reported_name);
    out->set_version(sensor.version);
  }
  for (const std::string& p : report.profiles) c.add_profiles(p);
  for (const std::string& name : report.selected_checks) c.add_selected_checks(name);
  for (const CheckReport& check : report.checks) {
    proto::Check* out = c.add_checks();
    out->set_id(check.id);
    out->set_profile(check.profile);
    out->set_name(check.name);
    out->set_adapter(check.adapter);
    out->set_robot(check.robot);
    out->set_sensor(check.sensor);
    out->set_verdict(std::string(toString(check.verdict)));
    for (const Figure& f : check.figures) {
      proto::Figure* figure = out->add_figures();
      figure->set_name(f.name);
      figure->set_value(f.value);
      if (f.threshold) figure->set_threshold(*f.threshold);
      figure->set_where(f.where);
      figure->set_passed(f.passed());
    }
    for (const std::string& m : check.messages) out->add_messages(m);
  }
  c.set_verdict(report.passed() ? "pass" : "fail");
  c.set_passed(static_cast<std::uint32_t>(report.count(Verdict::kPass)));
  c.set_failed(static_cast<std::uint32_t>(report.count(Verdict::kFail)));
  c.set_not_verified(static_cast<std::uint32_t>(report.count(Verdict::kNotVerified)));
  return c;
}

ConformanceReport fromProto(const proto::Certificate& c) {
  ConformanceReport report;
  report.suite_version = c.suite_version();
  report.sdk_version = c.sdk_version();
  report.git_revision = c.git_revision();
  report.date_utc = c.date_utc();
  report.machine = c.machine();
  for (const proto::Adapter& a : c.adapters()) {
    report.adapters.push_back({a.name(), a.robot(), a.reported_name(), a.version(), a.robot_model()});
  }
  for (const proto::Sensor& sensor : c.sensors()) {
    report.sensors.push_back({sensor.name(), sensor.reported_name(), sensor.version()});
  }
  report.profiles.assign(c.profiles().begin(), c.profiles().end());
  report.selected_checks.assign(c.selected_checks().begin(), c.selected_checks().end());
  for (const proto::Check& in : c.checks()) {
    CheckReport check{in.id(),      in.profile(), in.name(),
                      in.adapter(), in.robot(),   verdictFromString(in.verdict()),
                      {},           {},           in.sensor(),
                      {}};
    for (const proto::Figure& f : in.figures()) {
      check.figures.push_back({f.name(), f.value(),
                               f.has_threshold() ? std::optional<double>(f.threshold()) : std::nullopt,
                               f.where()});
    }
    check.messages.assign(in.messages().begin(), in.messages().end());
    report.checks.push_back(std::move(check));
  }
  return report;
}

proto::RunReport toRunReport(const ConformanceReport& report) {
  proto::RunReport run;
  *run.mutable_certificate() = toProto(report);
  for (const CheckReport& check : report.checks) {
    for (const Series& s : check.series) {
      proto::Series* out = run.add_series();
      out->set_check(check.id);
      out->set_plot(s.plot);
      out->set_label(s.label);
      out->set_x_label(s.x_label);
      out->set_y_label(s.y_label);
      out->mutable_x()->Add(s.x.begin(), s.x.end());
      out->mutable_y()->Add(s.y.begin(), s.y.end());
      out->set_markers(s.markers);
      out->set_log_y(s.log_y);
    }
  }
  return run;
}

ConformanceReport fromRunReport(const proto::RunReport& run) {
  ConformanceReport report = fromProto(run.certificate());
  for (const proto::Series& in : run.series()) {
    const auto check = std::find_if(report.checks.begin(), report.checks.end(),
                                    [&](const CheckReport& c) { return c.id == in.check(); });
    if (check == report.checks.end()) continue;
    check->series.push_back({in.plot(), in.label(), in.x_label(), in.y_label(),
                             std::vector<double>(in.x().begin(), in.x().end()),
                             std::vector<double>(in.y().begin(), in.y().end()), in.markers(), in.log_y()});
  }
  return report;
}

}  // namespace rlw::conformance
