#pragma once
// Plane geometry of the navigation world, in metres and radians; x east, y north, yaw
// counter-clockwise from +x (so TURN_LEFT adds yaw, as habitat's positive yaw).

#include <algorithm>
#include <cmath>

namespace anyact::sim::nav {

struct Vec2 {
  double x = 0, y = 0;
  Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(double s) const { return {x * s, y * s}; }
  bool operator==(const Vec2&) const = default;
};

inline double Dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double Cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double Norm(Vec2 a) { return std::sqrt(Dot(a, a)); }
inline double Distance(Vec2 a, Vec2 b) { return Norm(a - b); }
inline Vec2 FromAngle(double yaw) { return {std::cos(yaw), std::sin(yaw)}; }

// Distance from p to the segment [a, b].
inline double SegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = Dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(Dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return Distance(p, a + ab * t);
}

// True when the open segments [p, q] and [a, b] cross.
inline bool SegmentsCross(Vec2 p, Vec2 q, Vec2 a, Vec2 b) {
  const double d1 = Cross(q - p, a - p), d2 = Cross(q - p, b - p);
  const double d3 = Cross(b - a, p - a), d4 = Cross(b - a, q - a);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
         d4 != 0;
}

// An axis-aligned rectangle.
struct Rect {
  Vec2 min, max;
  bool Contains(Vec2 p) const {
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y;
  }
  Vec2 Center() const { return (min + max) * 0.5; }
  double Width() const { return max.x - min.x; }
  double Height() const { return max.y - min.y; }
};

struct Rgb {
  unsigned char r = 0, g = 0, b = 0;
};

// The agent's pose: position and yaw.
struct Pose {
  Vec2 position;
  double yaw = 0;
};

}  // namespace anyact::sim::nav
