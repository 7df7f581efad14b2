#include "sim_clients/planar_nav/map_view.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace anyact::sim::nav {
namespace {

cv::Scalar Bgr(Rgb c) { return cv::Scalar(c.b, c.g, c.r); }

}  // namespace

void DrawMap(const FloorPlan& plan, const std::vector<Vec2>& path, const Vec2* goal,
             const Pose& agent, double ppm, cv::Mat* out, const std::vector<Pillar>& pillars) {
  const double margin = 0.5;
  const int w = static_cast<int>((plan.bounds.Width() + 2 * margin) * ppm);
  const int h = static_cast<int>((plan.bounds.Height() + 2 * margin) * ppm);
  *out = cv::Mat(h, w, CV_8UC3, cv::Scalar(40, 40, 40));
  // y points up in the world and down in the image.
  auto px = [&](Vec2 p) {
    return cv::Point(static_cast<int>((p.x - plan.bounds.min.x + margin) * ppm),
                     static_cast<int>((plan.bounds.max.y + margin - p.y) * ppm));
  };
  for (const Room& r : plan.rooms) {
    cv::rectangle(*out, px(r.bounds.min), px(r.bounds.max), Bgr(r.floor), cv::FILLED);
    const cv::Point c = px(r.bounds.Center());
    cv::putText(*out, r.name, c - cv::Point(static_cast<int>(r.name.size() * 3), 0),
                cv::FONT_HERSHEY_SIMPLEX, 0.3, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
  }
  for (const Furniture& f : plan.furniture) {
    cv::rectangle(*out, px(f.center - f.half_size), px(f.center + f.half_size), Bgr(f.colour),
                  cv::FILLED);
  }
  for (const Wall& wall : plan.walls) {
    cv::line(*out, px(wall.a), px(wall.b), cv::Scalar(20, 20, 20), std::max(2, int(ppm * 0.1)));
  }
  for (size_t i = 1; i < path.size(); ++i) {
    cv::line(*out, px(path[i - 1]), px(path[i]), cv::Scalar(0, 140, 255), 2, cv::LINE_AA);
  }
  if (goal) cv::circle(*out, px(*goal), static_cast<int>(ppm * 0.25), cv::Scalar(0, 200, 0), -1);
  for (const Pillar& p : pillars) {
    const int r = std::max(2, static_cast<int>(ppm * p.radius));
    cv::circle(*out, px(p.centre), r, Bgr(p.colour), -1, cv::LINE_AA);
    cv::circle(*out, px(p.centre), r, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
  }
  const cv::Point a = px(agent.position);
  cv::circle(*out, a, std::max(3, int(ppm * 0.15)), cv::Scalar(0, 0, 230), -1, cv::LINE_AA);
  cv::line(*out, a, px(agent.position + FromAngle(agent.yaw) * 0.6), cv::Scalar(0, 0, 230), 2,
           cv::LINE_AA);
}

void ComposeView(const Frame& frame, const cv::Mat& map, cv::Mat* out) {
  cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<uint8_t*>(frame.rgb.data()));
  cv::Mat bgr, scaled;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  const double s = static_cast<double>(map.rows) / frame.height;
  cv::resize(bgr, scaled, cv::Size(), s, s, cv::INTER_NEAREST);
  cv::hconcat(scaled, map, *out);
}

void WritePng(const std::string& path, const cv::Mat& image) {
  if (!cv::imwrite(path, image)) throw core::RuntimeError("cannot write image " + path);
}

}  // namespace anyact::sim::nav
