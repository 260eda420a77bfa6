#include "core/sweep/sequence_metrics.h"

#include <limits>

#include <algorithm>

#include "core/multibody/state_layout.h"
#include "core/sequence/sequence_validation.h"

namespace units = drogue::core::models::units;

namespace drogue::core::sweep {
namespace {

namespace mb = multibody;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The state index of a node's c.g. altitude (Z of p_IBcm_I): the first three states of
/// either kind of node are its position (state_layout.h).
constexpr int kAltitudeState = 2;

}  // namespace

SequenceMetricSet::SequenceMetricSet(const sequence::SequenceCase& base) {
  using D = units::Dimension;
  std::vector<std::string> links;
  for (const mb::Link& l : base.initial.links) links.push_back(l.name);
  for (const mb::Riser& r : base.initial_risers) links.push_back(r.name);
  for (const sequence::Event& e : base.events) {
    for (const sequence::Action& a : e.actions) {
      if (a.kind == sequence::Action::Kind::kAddLink) links.push_back(a.link.name);
      if (a.kind == sequence::Action::Kind::kAddRiser) links.push_back(a.riser.name);
    }
  }
  for (const std::string& name : links) {
    // A riser expanded by the reader (segments "R/seg<j>") is one metric, R's.
    const std::string owner = name.substr(0, name.find('/'));
    if (links_.count(owner) != 0) continue;
    links_[owner] = static_cast<int>(metrics_.size());
    metrics_.push_back({"peak_tension." + owner, D::kForce});
    metrics_.push_back({"t_peak_tension." + owner, D::kTime});
  }
  // Per phase: the owners present in each phase of the base, events applied in listed order.
  std::vector<std::string> phases{"start"};
  for (const sequence::Event& e : base.events) phases.push_back(e.name);
  std::size_t phase = 0;
  sequence::ForEachSequencePhase(base, [&](const sequence::PhaseState& state) {
    const std::string& name = phases[std::min(phase++, phases.size() - 1)];
    for (const mb::Link& l : state.model.links) {
      const std::string owner = l.name.substr(0, l.name.find('/'));
      const std::string key = owner + "@" + name;
      if (links_.count(owner) == 0 || link_phases_.count(key) != 0) continue;
      link_phases_[key] = static_cast<int>(metrics_.size());
      metrics_.push_back({"peak_tension." + key, D::kForce});
      metrics_.push_back({"t_peak_tension." + key, D::kTime});
    }
  });
  for (const std::string& body : sequence::ListSequenceNames(base).nodes) {
    if (body.find('/') != std::string::npos) continue;  // a riser's bead
    bodies_[body] = static_cast<int>(metrics_.size());
    metrics_.push_back({"peak_aero." + body, D::kForce});
    metrics_.push_back({"t_peak_aero." + body, D::kTime});
    metrics_.push_back({"peak_body_load." + body, D::kForce});
    metrics_.push_back({"t_peak_body_load." + body, D::kTime});
  }
  for (const sequence::Event& e : base.events) {
    events_[e.name] = static_cast<int>(metrics_.size());
    metrics_.push_back({"t_event." + e.name, D::kTime});
  }
  end_time_ = static_cast<int>(metrics_.size());
  metrics_.push_back({"t_end", D::kTime});
  end_altitude_ = static_cast<int>(metrics_.size());
  metrics_.push_back({"Z_end", D::kLength});
  if (!base.initial.nodes.empty()) altitude_node_ = base.initial.nodes.front().name;
}

int SequenceMetricSet::LinkMetric(const std::string& link_name) const {
  const auto it = links_.find(link_name.substr(0, link_name.find('/')));
  return it == links_.end() ? -1 : it->second;
}

int SequenceMetricSet::LinkPhaseMetric(const std::string& link_name,
                                       const std::string& phase) const {
  const auto it = link_phases_.find(link_name.substr(0, link_name.find('/')) + "@" + phase);
  return it == link_phases_.end() ? -1 : it->second;
}

int SequenceMetricSet::BodyMetric(const std::string& body) const {
  const auto it = bodies_.find(body);
  return it == bodies_.end() ? -1 : it->second;
}

int SequenceMetricSet::EventMetric(const std::string& event) const {
  const auto it = events_.find(event);
  return it == events_.end() ? -1 : it->second;
}

SequenceMetricsAccumulator::SequenceMetricsAccumulator(const SequenceMetricSet& set)
    : set_(&set), values_(set.metrics().size(), kNaN) {}

void SequenceMetricsAccumulator::Observe(const sequence::SequenceRow& row) {
  const mb::Model& model = row.system->model();
  double altitude = kNaN;
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    if (model.nodes[n].name != set_->altitude_node()) continue;
    const mb::StateLayout& layout = row.system->layout();
    altitude = (*row.x)[layout.offset(static_cast<int>(n)) + kAltitudeState];
    break;
  }
  values_[static_cast<std::size_t>(set_->end_altitude_metric())] = altitude;
  values_[static_cast<std::size_t>(set_->end_time_metric())] = row.t_s;
}

void SequenceMetricsAccumulator::Finish(const sequence::SequenceResult& result) {
  // The peaks found on the integration (SequenceResult::peaks), a riser's the largest of its
  // segments' (the earliest on a tie: links are in the order they appear).
  const sequence::SequencePeaks& peaks = result.peaks;
  for (std::size_t l = 0; l < peaks.links.size(); ++l) {
    const int m = set_->LinkMetric(peaks.links[l]);
    const sequence::LoadPeak& p = peaks.overall[l];
    if (m < 0 || !p.seen) continue;
    double& peak = values_[static_cast<std::size_t>(m)];
    double& t_peak = values_[static_cast<std::size_t>(m) + 1];
    if (std::isnan(peak) || p.tension_N > peak || (p.tension_N == peak && p.t_s < t_peak)) {
      peak = p.tension_N;
      t_peak = p.t_s;
    }
  }
  // The largest of a pair (peak, time) so far and p: the earliest on a tie.
  const auto keep = [&](int m, const sequence::LoadPeak& p, bool with_time) {
    if (m < 0 || !p.seen) return;
    double& peak = values_[static_cast<std::size_t>(m)];
    const double t_peak = with_time ? values_[static_cast<std::size_t>(m) + 1] : 0.0;
    if (std::isnan(peak) || p.tension_N > peak || (with_time && p.tension_N == peak && p.t_s < t_peak)) {
      peak = p.tension_N;
      if (with_time) values_[static_cast<std::size_t>(m) + 1] = p.t_s;
    }
  };
  std::string by_events = "start";  // the phase's events (a cutter's phase counts for theirs)
  for (const sequence::PhasePeaks& phase : peaks.phases) {
    // A reefing cutter's phase "NODE.cutterK" (an event name has no '.') is part of the
    // events' phase it split.
    std::string events;
    for (std::size_t from = 0;;) {
      const std::size_t plus = phase.name.find('+', from);
      const std::string part = phase.name.substr(from, plus - from);
      if (part.find('.') == std::string::npos) events += (events.empty() ? "" : "+") + part;
      if (plus == std::string::npos) break;
      from = plus + 1;
    }
    if (!events.empty()) by_events = events;
    // "a+b": events fired at one instant began one phase; it is each one's.
    const std::string& name = by_events;
    std::size_t from = 0;
    for (;;) {
      const std::size_t plus = name.find('+', from);
      const std::string event = name.substr(from, plus - from);
      for (std::size_t l = 0; l < peaks.links.size(); ++l) {
        keep(set_->LinkPhaseMetric(peaks.links[l], event), phase.links[l], true);
      }
      if (plus == std::string::npos) break;
      from = plus + 1;
    }
  }
  for (std::size_t b = 0; b < peaks.bodies.size(); ++b) {
    const int m = set_->BodyMetric(peaks.bodies[b]);
    keep(m, peaks.overall_aero[b], true);
    keep(m < 0 ? -1 : m + 2, peaks.overall_body_load[b], true);
  }
  for (const sequence::EventRecord& e : result.events) {
    const int m = set_->EventMetric(e.name);
    if (m >= 0) values_[static_cast<std::size_t>(m)] = e.time_s;
  }
  values_[static_cast<std::size_t>(set_->end_time_metric())] = result.t_final_s;
}

}  // namespace drogue::core::sweep
