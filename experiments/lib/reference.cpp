#include "reference.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <iomanip>
#include <sstream>
#include <cmath>
#include <functional>
#include <vector>

#include "ccd/mesh.h"
#include "fcl_distance_oracle.h"
#include "frames.h"

namespace experiments {

ReferenceOracle::ReferenceOracle(const ccd::Mesh& moving, const ccd::Mesh& fixed)
    : fcl_(std::make_unique<baselines::FclDistanceOracle>(moving, fixed)), moving_radius_(0.0) {
  for (const auto& t : moving.triangles)
    for (std::int32_t v : t) moving_radius_ = std::max(moving_radius_, moving.vertices[v].norm());
}

ReferenceOracle::~ReferenceOracle() = default;

double ReferenceOracle::distance_at(const ccd::CcdQuery& query, double t, ccd::Vec3* point_moving,
                                    ccd::Vec3* point_fixed) {
  return fcl_->distance(query.moving.at(t), query.fixed, point_moving, point_fixed);
}

namespace {

// The earliest time in [t0, t1] at which `hit` holds, given the distance and the speed
// bound, by certified subdivision (ReferenceOracle). `hit` is false at t0.
class EarliestSearch {
 public:
  EarliestSearch(std::function<double(double)> distance, std::function<bool(double, double)> hit, double target,
                 double speed, double resolution)
      : distance_(std::move(distance)), hit_(std::move(hit)), target_(target), speed_(speed),
        resolution_(resolution) {}

  // -1 when `hit` holds nowhere in (t0, t1] (up to the uncertain intervals).
  double run(double t0, double d0, double t1, double d1, bool hit1) {
    const double found = search(t0, d0, t1, d1, hit1);
    // The intervals just before the answer are its own resolution, not a doubt.
    for (double end : uncertain_ends_)
      if (found < 0.0 || end < found - 2.0 * resolution_) ++uncertain;
    return found;
  }

  int uncertain = 0;
  long calls = 0;

 private:
  double search(double a, double da, double b, double db, bool hit_b) {
    if (!hit_b && (da + db - speed_ * (b - a)) / 2.0 > target_) return -1.0;  // certified clear
    if (b - a < resolution_) {
      if (hit_b) return b;
      uncertain_ends_.push_back(b);
      return -1.0;
    }
    const double m = 0.5 * (a + b);
    const double dm = distance_(m);
    ++calls;
    const bool hit_m = hit_(m, dm);
    const double left = search(a, da, m, dm, hit_m);
    if (left >= 0.0) return left;
    if (hit_m) return m;
    return search(m, dm, b, db, hit_b);
  }

  std::function<double(double)> distance_;
  std::function<bool(double, double)> hit_;
  double target_, speed_, resolution_;
  std::vector<double> uncertain_ends_;
};

}  // namespace

ReferenceAnswer ReferenceOracle::answer(const ccd::CcdQuery& query, double resolution) {
  const auto start = std::chrono::steady_clock::now();
  ReferenceAnswer out;
  // The motion seen from the fixed model: |v| + |w| R bounds every point's speed.
  const ccd::LinearMotion relative = query.moving.relative_to(query.fixed);
  const double speed = relative.linear_velocity().norm() + relative.angular_velocity().norm() * moving_radius_;
  auto distance = [&](double t) { return distance_at(query, t); };

  const double d0 = distance(0.0), d1 = distance(1.0);
  out.distance_calls = 2;
  // t_thr: the first time the distance is at most the threshold.
  auto within = [&](double, double d) { return d <= query.threshold; };
  EarliestSearch thr(distance, within, query.threshold, speed, resolution);
  out.t_thr = d0 <= query.threshold ? 0.0 : thr.run(0.0, d0, 1.0, d1, within(1.0, d1));
  out.distance_calls += thr.calls;
  out.uncertain_intervals += thr.uncertain;

  // t_touch: never before t_thr; the collision test decides touching, the distance certifies.
  if (out.t_thr >= 0.0) {
    auto touching = [&](double t, double d) { return d <= 0.0 || fcl_->touching(query.moving.at(t), query.fixed); };
    const double a = out.t_thr, da = distance(a);
    if (touching(a, da)) {
      out.t_touch = a;
    } else {
      EarliestSearch touch(distance, touching, 0.0, speed, resolution);
      out.t_touch = touch.run(a, da, 1.0, d1, touching(1.0, d1));
      out.distance_calls += touch.calls + 1;
      out.uncertain_intervals += touch.uncertain;
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

std::vector<ReferenceAnswer> reference_answers(ReferenceOracle& oracle, const std::vector<Frame>& frames,
                                               std::size_t count, double threshold, double resolution,
                                               const std::string& progress) {
  std::vector<ReferenceAnswer> answers;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < count; ++k) {
    answers.push_back(oracle.answer(ccd::CcdQuery{frames[k].moving, frames[k].fixed, threshold}, resolution));
    if (!progress.empty() && ((k + 1) % 20 == 0 || k + 1 == count))
      std::cerr << "\r" << progress << " reference frame " << k + 1 << "/" << count << ", " << std::fixed
                << std::setprecision(1) << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
                << " s" << std::defaultfloat << std::flush;
  }
  if (!progress.empty()) std::cerr << "\n";
  return answers;
}

std::string references_csv(const std::vector<ReferenceAnswer>& answers) {
  std::ostringstream csv;
  csv << std::setprecision(17) << "frame,t_thr,t_touch,uncertain_intervals,distance_calls,seconds\n";
  for (std::size_t k = 0; k < answers.size(); ++k) {
    const ReferenceAnswer& r = answers[k];
    csv << k << ',' << r.t_thr << ',' << r.t_touch << ',' << r.uncertain_intervals << ',' << r.distance_calls << ','
        << r.seconds << '\n';
  }
  return csv.str();
}

std::vector<ReferenceAnswer> read_references(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ccd::InputError(path + ": cannot open reference file");
  std::string line;
  if (!std::getline(in, line) || line != "frame,t_thr,t_touch,uncertain_intervals,distance_calls,seconds")
    throw ccd::InputError(path + ": not a reference file (unexpected header)");
  std::vector<ReferenceAnswer> answers;
  for (std::size_t row = 1; std::getline(in, line); ++row) {
    std::istringstream fields(line);
    ReferenceAnswer r;
    long frame = -1;
    char c1, c2, c3, c4, c5;
    if (!(fields >> frame >> c1 >> r.t_thr >> c2 >> r.t_touch >> c3 >> r.uncertain_intervals >> c4 >>
          r.distance_calls >> c5 >> r.seconds) ||
        frame != static_cast<long>(answers.size()))
      throw ccd::InputError(path + ": row " + std::to_string(row) + " is malformed");
    answers.push_back(r);
  }
  return answers;
}

Verdict classify(const ReferenceAnswer& reference, const ccd::CcdResult& result, double distance_at_toc,
                 double threshold) {
  if (result.status != ccd::QueryStatus::ok) return Verdict::gave_up;
  if (!result.collide) return reference.t_thr >= 0.0 ? Verdict::missed : Verdict::correct;
  if (reference.t_thr < 0.0) return distance_at_toc > threshold ? Verdict::false_contact : Verdict::correct;
  // After touching is late whatever the distance there; before it, the reference distance
  // at the reported time decides. Models that touch at t = 0 have no earlier time: the
  // answer t = 0 is the one the method must give (issue "RSS-CA": contact at time 0).
  const bool touching_from_start = reference.t_touch == 0.0 && result.toc == 0.0;
  if (reference.t_touch >= 0.0 && result.toc >= reference.t_touch && !touching_from_start) return Verdict::late;
  return distance_at_toc > threshold ? Verdict::early : Verdict::correct;
}

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::correct: return "correct";
    case Verdict::missed: return "missed";
    case Verdict::false_contact: return "false_contact";
    case Verdict::early: return "early";
    case Verdict::late: return "late";
    case Verdict::gave_up: return "gave_up";
  }
  return "?";
}

}  // namespace experiments
