#include "nets/training_set.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>

#include "nets/dataset/augment_filter.h"
#include "nets/dataset/augment_zero_cap.h"
#include "nets/dataset/augment_zoom_stop.h"

namespace sp::nets {
namespace {

float label_of(const data::FrameLabel& l, bool speed) {
  return static_cast<float>(speed ? l.label_speed_mps : l.curvature_1pm);
}

TrainSequence refs(std::uint32_t d, std::uint32_t s, const std::vector<data::FrameLabel>& labels,
                   const std::vector<std::size_t>& keep, bool speed, const std::string& kind) {
  TrainSequence out;
  out.kind = kind;
  out.frames.reserve(keep.size());
  for (std::size_t k : keep)
    out.frames.push_back({d, s, static_cast<std::uint32_t>(k), 1.0F, label_of(labels[k], speed),
                          static_cast<float>(labels[k].speed_mps)});
  return out;
}

std::vector<std::size_t> intersect(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) {
  std::vector<std::size_t> out;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

}  // namespace

std::size_t TrainingSet::train_frames() const {
  std::size_t n = 0;
  for (const auto& s : train) n += s.frames.size();
  return n;
}

std::size_t TrainingSet::val_frames() const {
  std::size_t n = 0;
  for (const auto& s : val) n += s.frames.size();
  return n;
}

std::vector<std::string> TrainingSet::ids() const {
  std::vector<std::string> out;
  for (std::size_t d = 0; d < train_datasets; ++d) out.push_back(datasets[d].id());
  return out;
}

std::vector<std::string> TrainingSet::val_ids() const {
  std::vector<std::string> out;
  for (std::size_t d = train_datasets; d < datasets.size(); ++d) out.push_back(datasets[d].id());
  return out;
}

TrainingSet build_training_set(const std::vector<std::string>& dirs, const TrainingSetOptions& opt) {
  if (const std::string why = opt.augment.validate(); !why.empty())
    throw std::invalid_argument("augmentation config: " + why);
  if (!(opt.val_fraction > 0.0 && opt.val_fraction < 1.0))
    throw std::invalid_argument("val_fraction must be in (0, 1)");
  TrainingSet set;
  for (const auto& dir : dirs) set.datasets.push_back(data::Dataset::open(dir));
  set.train_datasets = set.datasets.size();
  for (const auto& dir : opt.val_dirs) {
    data::Dataset ds = data::Dataset::open(dir);
    for (std::size_t d = 0; d < set.train_datasets; ++d)
      if (set.datasets[d].id() == ds.id())
        throw std::invalid_argument("--val-data " + dir + ": the same dataset as --data " + dirs[d] +
                                    " (validation must be data the training does not see)");
    set.datasets.push_back(std::move(ds));
  }
  const bool val_split = opt.val_dirs.empty();

  // One style unless a mix is asked for.
  std::set<std::string> present;
  for (const auto& ds : set.datasets)
    for (std::uint32_t s = 0; s < ds.size(); ++s)
      if (ds.info(s).kind == "drive") present.insert(ds.info(s).style);
  auto list = [](const std::set<std::string>& v) {
    std::string out;
    for (const auto& s : v) out += (out.empty() ? "" : ", ") + (s.empty() ? std::string("(none)") : s);
    return out;
  };
  if (!opt.style.empty() && present.count(opt.style) == 0)
    throw std::invalid_argument("--style " + opt.style + ": no drive sequence of that style (the datasets hold " +
                                list(present) + ")");
  if (opt.style.empty() && !opt.mix_styles && present.size() > 1)
    throw std::invalid_argument("the datasets hold the driver styles " + list(present) +
                                ": train on one with --style NAME, or on the mix with --mix-styles");
  auto style_ok = [&](const data::SequenceInfo& info) { return opt.style.empty() || info.style == opt.style; };
  if (opt.style.empty())
    set.styles.assign(present.begin(), present.end());
  else
    set.styles = {opt.style};

  // Seeded validation draw over all drive sequences of the training datasets (no validation
  // datasets given).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> drives;
  for (std::uint32_t d = 0; d < set.train_datasets; ++d)
    for (std::uint32_t s = 0; s < set.datasets[d].size(); ++s)
      if (set.datasets[d].info(s).kind == "drive" && style_ok(set.datasets[d].info(s))) drives.emplace_back(d, s);
  std::mt19937_64 rng(opt.seed);
  std::shuffle(drives.begin(), drives.end(), rng);
  const auto n_val =
      val_split ? std::max<std::size_t>(1, static_cast<std::size_t>(opt.val_fraction * drives.size() + 0.5)) : 0;
  if (val_split && drives.size() < n_val + 1)
    throw std::invalid_argument("need at least 2 drive sequences to split train/val");
  std::vector<std::vector<bool>> is_val(set.datasets.size());
  for (std::uint32_t d = 0; d < set.datasets.size(); ++d) is_val[d].assign(set.datasets[d].size(), false);
  for (std::size_t i = 0; i < n_val; ++i) is_val[drives[i].first][drives[i].second] = true;

  // Validation datasets: every drive sequence of the style, round-robin over the datasets.
  std::vector<std::vector<TrainSequence>> val_of(set.datasets.size());
  for (std::uint32_t d = static_cast<std::uint32_t>(set.train_datasets); d < set.datasets.size(); ++d) {
    const data::Dataset& ds = set.datasets[d];
    for (std::uint32_t s = 0; s < ds.size(); ++s) {
      if (ds.info(s).kind != "drive" || !style_ok(ds.info(s))) continue;
      std::vector<std::size_t> all(ds.labels(s).size());
      std::iota(all.begin(), all.end(), std::size_t{0});
      val_of[d].push_back(refs(d, s, ds.labels(s), all, opt.speed, "drive"));
    }
  }
  for (std::size_t round = 0;; ++round) {
    bool any = false;
    for (auto& seqs : val_of)
      if (round < seqs.size()) set.val.push_back(std::move(seqs[round])), any = true;
    if (!any) break;
  }
  if (!val_split && set.val.empty())
    throw std::invalid_argument("--val-data: no drive sequence" +
                                (opt.style.empty() ? std::string() : " of style " + opt.style) +
                                " in the validation datasets");

  for (std::uint32_t d = 0; d < set.train_datasets; ++d) {
    const data::Dataset& ds = set.datasets[d];
    const bool filter_speed = opt.speed && opt.filtering;
    std::vector<bool> keep_seq(ds.size(), true);
    if (filter_speed) keep_seq = data::keep_sequences(ds, opt.augment.filter);
    for (std::uint32_t s = 0; s < ds.size(); ++s) {
      const data::SequenceInfo& info = ds.info(s);
      if (!style_ok(info)) continue;
      const auto& labels = ds.labels(s);
      std::vector<std::size_t> all(labels.size());
      std::iota(all.begin(), all.end(), std::size_t{0});
      if (is_val[d][s]) {
        set.val.push_back(refs(d, s, labels, all, opt.speed, info.kind));
        continue;
      }
      const bool wanted = info.kind == "drive" || (!opt.speed && info.kind == "lateral_aug" && opt.augment.use_lateral_aug);
      if (!wanted) continue;
      if (!keep_seq[s]) {
        ++set.dropped_sequences;
        continue;
      }
      std::vector<std::size_t> keep = data::zero_cap_keep(labels, opt.augment.zero_cap);
      if (filter_speed && info.is_restart && s > 0) {
        const auto& before = ds.labels(s - 1).back();
        keep = intersect(keep, data::inferable_frames(info, labels, before.stop_cause, before.stop_dist_m,
                                                      opt.augment.filter));
      }
      set.dropped_frames += labels.size() - keep.size();
      if (keep.empty()) continue;
      set.train.push_back(refs(d, s, labels, keep, opt.speed, info.kind));
      const data::ZoomStopConfig& z = opt.augment.zoom_stop;
      if (opt.speed && z.enabled && data::qualifies_for_zoom_stop(info)) {
        TrainSequence copy = set.train.back();
        copy.kind = "zoom_stop";
        const FrameRef last = copy.frames.back();
        for (int k = 1; k <= z.frames; ++k) {
          FrameRef r = last;
          r.zoom = static_cast<float>(1.0 + (z.max_zoom - 1.0) * k / z.frames);
          r.label = 0.0F;
          // The zoom shows the car still closing in, at a speed no log holds: not an ego target.
          r.ego = std::numeric_limits<float>::quiet_NaN();
          copy.frames.push_back(r);
        }
        set.train.push_back(std::move(copy));
        ++set.zoom_stop_sequences;
      }
    }
  }
  if (set.train.empty()) throw std::invalid_argument("no training sequence left after the split and filtering");
  return set;
}

cv::Mat load_frame(const TrainingSet& set, const FrameRef& ref) {
  cv::Mat img = set.datasets.at(ref.dataset).frame(ref.seq, ref.frame);
  return ref.zoom > 1.0F ? data::centre_zoom(img, ref.zoom) : img;
}

}  // namespace sp::nets
