// anyact lam inspect: the paper's Figure 5 for our LAM. Every frame pair of the datasets is
// labelled; pairs are grouped by their whole token group (the N codes of one latent action) and
// each row of the image shows pairs of one group, from as many embodiments as received it.

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <set>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/log.h"
#include "core/progress.h"
#include "learning/lam/lam_folder.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

using namespace anyact::learning::lam;

struct InspectOptions {
  std::string lam, out = "lam_inspect.png";
  std::vector<std::string> data;
  int rows = 8, cols = 6, cell = 96, stride = 2, threads = 2;
  uint64_t seed = 1;
};

// One frame (3 x S x S uint8) as a BGR image of cell x cell pixels.
cv::Mat FrameImage(const torch::Tensor& chw, int cell) {
  const torch::Tensor hwc = chw.permute({1, 2, 0}).contiguous();
  cv::Mat rgb(static_cast<int>(hwc.size(0)), static_cast<int>(hwc.size(1)), CV_8UC3,
              hwc.data_ptr<uint8_t>());
  cv::Mat bgr, scaled;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::resize(bgr, scaled, {cell, cell}, 0, 0, cv::INTER_AREA);
  return scaled;
}

void Text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.4) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, {30, 30, 30}, 1, cv::LINE_AA);
}

int Run(const InspectOptions& o) {
  for (const auto& [key, v] : {std::pair{"--rows", o.rows},
                               {"--cols", o.cols},
                               {"--cell", o.cell},
                               {"--stride", o.stride}}) {
    if (v < 1) throw core::ConfigError("lam inspect", key, std::to_string(v), "must be >= 1");
  }
  LamFolder lam = LoadLamFolder(o.lam);
  const LabelledPairs labelled = LabelDatasets(lam, o.data, o.stride, true, o.threads);
  const PairDataset& data = labelled.data;
  const torch::Tensor tokens = labelled.tokens().contiguous();
  const std::string codebook = lam.codebook();

  // Groups by the whole token tuple: pair ids per embodiment.
  std::map<std::vector<int64_t>, std::map<std::string, std::vector<int64_t>>> groups;
  for (int64_t p = 0; p < data.num_pairs(); ++p) {
    const torch::Tensor row = tokens[p];
    std::vector<int64_t> key(row.data_ptr<int64_t>(), row.data_ptr<int64_t>() + row.numel());
    groups[key][data.episodes()[data.EpisodeOf(p)].embodiment].push_back(p);
  }
  // Rows: the groups shared by the most embodiments, then the most pairs.
  std::vector<std::pair<std::vector<int64_t>, std::map<std::string, std::vector<int64_t>>>> ranked(
      groups.begin(), groups.end());
  auto size_of = [](const auto& g) {
    size_t n = 0;
    for (const auto& [e, ids] : g.second) n += ids.size();
    return n;
  };
  std::stable_sort(ranked.begin(), ranked.end(), [&](const auto& a, const auto& b) {
    if (a.second.size() != b.second.size()) return a.second.size() > b.second.size();
    return size_of(a) > size_of(b);
  });
  const int rows = std::min<int>(o.rows, static_cast<int>(ranked.size()));
  const int label_w = 150, pad = 6, pair_w = 2 * o.cell + 2, caption = 14;
  const std::string title =
      fmt::format("{}: {} codebook, {} groups over {} pairs; cells: o_t | o_t+k", o.lam, codebook,
                  groups.size(), data.num_pairs());
  int baseline = 0;
  const int title_w = cv::getTextSize(title, cv::FONT_HERSHEY_SIMPLEX, 0.4, 1, &baseline).width;
  cv::Mat img(rows * (o.cell + caption + pad) + 30,
              std::max(label_w + o.cols * (pair_w + pad), title_w + 12), CV_8UC3,
              cv::Scalar(255, 255, 255));
  Text(img, title, {6, 18});
  std::mt19937_64 rng(o.seed);
  std::printf("| row | tokens | embodiments | pairs |\n|---|---|---|---|\n");
  for (int r = 0; r < rows; ++r) {
    const auto& [key, by_embodiment] = ranked[static_cast<size_t>(r)];
    const int y = 30 + r * (o.cell + caption + pad);
    std::string name = "[";
    for (size_t i = 0; i < key.size(); ++i) name += (i ? " " : "") + std::to_string(key[i]);
    name += "]";
    Text(img, name, {6, y + o.cell / 2}, 0.45);
    Text(img, fmt::format("{} pairs", size_of(ranked[static_cast<size_t>(r)])),
         {6, y + o.cell / 2 + 18});
    // Round-robin over embodiments so every one that shares the group is shown.
    std::vector<std::pair<std::string, std::vector<int64_t>>> pools(by_embodiment.begin(),
                                                                    by_embodiment.end());
    for (auto& [e, ids] : pools) std::shuffle(ids.begin(), ids.end(), rng);
    std::string names;
    for (const auto& [e, ids] : pools) names += (names.empty() ? "" : ", ") + e;
    std::printf("| %d | %s | %s | %zu |\n", r, name.c_str(), names.c_str(),
                size_of(ranked[static_cast<size_t>(r)]));
    int c = 0;
    for (size_t round = 0; c < o.cols; ++round) {
      bool any = false;
      for (const auto& [e, ids] : pools) {
        if (round >= ids.size() || c >= o.cols) continue;
        any = true;
        const FramePair f = data.FramesOf(ids[round]);
        const LamEpisode& ep = data.episodes()[data.EpisodeOf(ids[round])];
        const int x = label_w + c * (pair_w + pad);
        FrameImage(ep.frames[f.first], o.cell).copyTo(img(cv::Rect(x, y, o.cell, o.cell)));
        FrameImage(ep.frames[f.second], o.cell)
            .copyTo(img(cv::Rect(x + o.cell + 2, y, o.cell, o.cell)));
        Text(img, fmt::format("{} t={} k={}", e, f.first, f.second - f.first),
             {x, y + o.cell + caption - 2}, 0.35);
        ++c;
      }
      if (!any) break;
    }
  }
  if (!cv::imwrite(o.out, img)) throw core::RuntimeError(o.out + ": cannot write the image");
  std::printf("\nwrote %s (%d rows of the %zu token groups)\n", o.out.c_str(), rows, groups.size());
  return 0;
}

}  // namespace

void RegisterLamInspect(CLI::App& app) {
  auto* lam = app.add_subcommand("lam", "Look into a latent action model")->require_subcommand(1);
  auto o = std::make_shared<InspectOptions>();
  auto* sub = lam->add_subcommand(
      "inspect", "Grid of frame pairs from different embodiments that got the same tokens");
  sub->add_option("--lam", o->lam, "a `train lam` output folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--data", o->data, "HDF5 datasets")->required()->check(CLI::ExistingFile);
  sub->add_option("--threads", o->threads, "compute threads")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->add_option("--out", o->out, "PNG to write")->capture_default_str();
  sub->add_option("--rows", o->rows, "token groups to show")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  sub->add_option("--cols", o->cols, "pairs per group")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  sub->add_option("--cell", o->cell, "pixels per frame")
      ->capture_default_str()
      ->check(CLI::Range(8, 1024));
  sub->add_option("--stride", o->stride, "frames between pairs")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  sub->add_option("--seed", o->seed, "which pairs of a group are shown")->capture_default_str();
  SetAction(sub, [o] { return Run(*o); });
  RegisterLamProbe(lam);
  RegisterLamCurves(lam);
}

}  // namespace anyact::tools
