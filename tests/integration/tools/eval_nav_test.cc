// `anyact eval nav --trajectories`: from the written file and the split's own files alone, an
// outside tool recomputes every metric of every scored episode (NE, SR, OSR, TL, SPL, nDTW),
// with its own code, here.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/subprocess.h"

namespace anyact::tools {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

json Load(const std::string& path) {
  std::ifstream f(path);
  return json::parse(f);
}

double Distance(const json& a, const json& b) {
  return std::hypot(a[0].get<double>() - b[0].get<double>(),
                    a[1].get<double>() - b[1].get<double>());
}

// VLN-CE's nDTW: exp(-DTW(Q, R) / (|R| d_th)), Q without consecutive duplicate positions.
double Ndtw(const json& positions, const json& reference, double d_th) {
  std::vector<json> q;
  for (const json& p : positions)
    if (q.empty() || Distance(q.back(), p) > 0) q.push_back(p);
  const size_t n = q.size(), m = reference.size();
  std::vector<std::vector<double>> d(n + 1, std::vector<double>(m + 1, INFINITY));
  d[0][0] = 0;
  for (size_t i = 1; i <= n; ++i)
    for (size_t j = 1; j <= m; ++j)
      d[i][j] = Distance(q[i - 1], reference[j - 1]) +
                std::min({d[i - 1][j], d[i][j - 1], d[i - 1][j - 1]});
  return std::exp(-d[n][m] / (m * d_th));
}

TEST(EvalNavTest, TrajectoriesAloneRecomputeEveryMetric) {
  const std::string dir = ::testing::TempDir() + "anyact_eval_nav_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  auto episodes = core::Subprocess::Start(
      {ANYACT_BIN, "datagen", "nav-episodes", "--out", dir + "/r2r", "--scale", "0.003"},
      dir + ".episodes.txt");
  ASSERT_EQ(episodes.Wait(120s), 0);
  const std::string file = dir + "/trajectories.json";
  auto eval = core::Subprocess::Start(
      {ANYACT_BIN, "eval", "nav", "--episodes", dir + "/r2r", "--split", "val_unseen", "--agents",
       "expert", "random", "forward", "--trajectories", file},
      dir + ".eval.txt");
  ASSERT_EQ(eval.Wait(120s), 0);
  const json t = Load(file);
  const json split = Load(dir + "/r2r/val_unseen/val_unseen.json");
  const json gt = Load(dir + "/r2r/val_unseen/val_unseen_gt.json");
  std::map<uint64_t, json> by_id;
  for (const json& e : split["episodes"]) by_id[e["episode_id"].get<uint64_t>()] = e;
  ASSERT_EQ(t["split"], "val_unseen");
  ASSERT_EQ(t["runs"].size(), 6u);  // 3 agents x 2 protocols
  constexpr double kDth = 3.0, kTol = 1e-6;
  size_t checked = 0;
  for (const json& run : t["runs"]) {
    ASSERT_EQ(run["episodes"].size(), split["episodes"].size()) << run["agent"];
    for (const json& e : run["episodes"]) {
      const json& p = e["positions"];
      const json& geo = e["geodesic_distance"];
      ASSERT_EQ(p.size(), geo.size());
      ASSERT_GE(p.size(), 1u);
      const json& m = e["metrics"];
      const double ne = geo.back().get<double>();
      double min_geo = std::numeric_limits<double>::infinity(), tl = 0;
      for (size_t i = 0; i < p.size(); ++i) {
        min_geo = std::min(min_geo, geo[i].get<double>());
        if (i > 0) tl += Distance(p[i - 1], p[i]);
      }
      const double sr = e["stop_called"].get<bool>() && ne < kDth ? 1 : 0;
      const json& episode = by_id.at(e["episode_id"].get<uint64_t>());
      EXPECT_EQ(e["trajectory_id"], episode["trajectory_id"]);
      const double l = episode["info"]["geodesic_distance"].get<double>();
      const std::string id = std::to_string(e["episode_id"].get<uint64_t>());
      EXPECT_NEAR(m["ne"].get<double>(), ne, kTol);
      EXPECT_EQ(m["sr"].get<double>(), sr) << run["agent"] << " " << id;
      EXPECT_EQ(m["osr"].get<double>(), min_geo < kDth ? 1 : 0);
      EXPECT_NEAR(m["tl"].get<double>(), tl, kTol);
      EXPECT_NEAR(m["spl"].get<double>(), sr * l / std::max(l, tl), 1e-4);
      EXPECT_NEAR(m["ndtw"].get<double>(), Ndtw(p, gt[id]["locations"], kDth), 1e-6);
      ++checked;
    }
  }
  EXPECT_GT(checked, 0u);
  // The printed table parses, and its SR column is the trajectories' mean: the expert's is 1.
  std::ifstream printed(dir + ".eval.txt");
  std::map<std::string, double> sr_printed;
  for (std::string line; std::getline(printed, line);) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string c; std::getline(row, c, '|');) cells.push_back(c);
    if (cells.size() != 11 || cells[1].find("agent") != std::string::npos ||
        cells[1].find("---") != std::string::npos) {
      continue;
    }
    auto trim = [](std::string c) { return c.substr(1, c.size() - 2); };
    sr_printed[trim(cells[1]) + "/" + trim(cells[2])] = std::stod(cells[5]);
  }
  ASSERT_EQ(sr_printed.size(), 6u) << "the table did not parse";
  EXPECT_EQ(sr_printed.at("expert/VLN-CE"), 1.0);
  for (const json& run : t["runs"]) {
    double sum = 0;
    for (const json& e : run["episodes"]) sum += e["metrics"]["sr"].get<double>();
    const std::string key =
        run["agent"].get<std::string>() + "/" +
        (run["protocol"].get<std::string>() == "vln_ce" ? "VLN-CE"
                                                        : "UniVLA (ends at oracle success)");
    ASSERT_EQ(sr_printed.count(key), 1u) << key;
    EXPECT_NEAR(sr_printed.at(key), sum / run["episodes"].size(), 5e-4) << key;
  }
  // An existing file is not replaced without --force.
  auto again = core::Subprocess::Start({ANYACT_BIN, "eval", "nav", "--episodes", dir + "/r2r",
                                        "--split", "val_unseen", "--trajectories", file},
                                       dir + ".again.txt");
  EXPECT_NE(again.Wait(120s), 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace anyact::tools
