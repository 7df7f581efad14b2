#include "sim_clients/planar_nav/floor_plan.h"

#include <map>
#include <random>

namespace anyact::sim::nav {
namespace {

struct FurnitureSpec {
  const char* name;
  double w, d, h;  // width, depth, height in metres
  Rgb colour;
};

// What each room type holds; the first items are the landmarks instructions name most.
std::vector<FurnitureSpec> FurnitureOf(RoomType type) {
  switch (type) {
    case RoomType::kKitchen:
      return {{"counter", 2.4, 0.6, 0.9, {200, 200, 190}},
              {"fridge", 0.7, 0.7, 1.8, {230, 230, 235}},
              {"kitchen table", 1.2, 0.8, 0.75, {150, 100, 60}}};
    case RoomType::kLivingRoom:
      return {{"sofa", 2.0, 0.9, 0.8, {60, 80, 160}},
              {"coffee table", 1.0, 0.6, 0.45, {120, 80, 50}},
              {"tv stand", 1.6, 0.45, 0.6, {40, 40, 40}},
              {"plant", 0.5, 0.5, 1.2, {40, 150, 50}}};
    case RoomType::kBedroom:
      return {{"bed", 1.6, 2.0, 0.6, {190, 60, 70}},
              {"wardrobe", 1.2, 0.6, 2.0, {110, 70, 40}},
              {"nightstand", 0.5, 0.4, 0.55, {160, 120, 80}}};
    case RoomType::kBathroom:
      return {{"bathtub", 1.7, 0.75, 0.55, {245, 245, 250}},
              {"sink", 0.6, 0.45, 0.85, {210, 220, 230}},
              {"toilet", 0.45, 0.7, 0.75, {250, 250, 250}}};
    case RoomType::kOffice:
      return {{"desk", 1.4, 0.7, 0.75, {90, 60, 40}},
              {"bookshelf", 1.0, 0.35, 1.9, {140, 90, 50}},
              {"office chair", 0.6, 0.6, 1.0, {20, 20, 20}}};
    case RoomType::kDiningRoom:
      return {{"dining table", 1.8, 1.0, 0.75, {130, 80, 45}},
              {"cabinet", 1.2, 0.5, 1.1, {100, 60, 40}},
              {"plant", 0.5, 0.5, 1.2, {40, 150, 50}}};
    case RoomType::kHallway:
      return {{"plant", 0.5, 0.5, 1.2, {40, 150, 50}}, {"bench", 1.2, 0.4, 0.5, {120, 90, 60}}};
  }
  return {};
}

Rgb FloorOf(RoomType type) {
  switch (type) {
    case RoomType::kHallway:
      return {150, 130, 110};
    case RoomType::kKitchen:
      return {200, 190, 170};
    case RoomType::kLivingRoom:
      return {140, 100, 70};
    case RoomType::kBedroom:
      return {170, 150, 190};
    case RoomType::kBathroom:
      return {180, 210, 220};
    case RoomType::kOffice:
      return {120, 120, 110};
    case RoomType::kDiningRoom:
      return {160, 110, 80};
  }
  return {};
}

Rgb Jitter(Rgb c, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> d(-12, 12);
  auto f = [&](unsigned char v) {
    return static_cast<unsigned char>(std::clamp(v + d(rng), 0, 255));
  };
  return {f(c.r), f(c.g), f(c.b)};
}

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Splits [0, length] into n widths in [lo, hi] that add up to length.
std::vector<double> Partition(double length, int n, std::mt19937_64& rng) {
  std::vector<double> w(n);
  double sum = 0;
  for (double& x : w) sum += (x = Uniform(rng, 0.8, 1.2));
  for (double& x : w) x *= length / sum;
  return w;
}

// A wall from a to b (axis-aligned) with door gaps centred at the given coordinates.
void AddWall(Vec2 a, Vec2 b, std::vector<double> gaps, double door, Rgb colour,
             std::vector<Wall>* walls) {
  const bool horizontal = a.y == b.y;
  double start = horizontal ? a.x : a.y;
  const double end = horizontal ? b.x : b.y;
  std::sort(gaps.begin(), gaps.end());
  auto at = [&](double s) { return horizontal ? Vec2{s, a.y} : Vec2{a.x, s}; };
  for (double g : gaps) {
    if (g - door / 2 > start) walls->push_back({at(start), at(g - door / 2), colour});
    start = g + door / 2;
  }
  if (end > start) walls->push_back({at(start), at(end), colour});
}

}  // namespace

const char* RoomTypeName(RoomType type) {
  switch (type) {
    case RoomType::kHallway:
      return "hallway";
    case RoomType::kKitchen:
      return "kitchen";
    case RoomType::kLivingRoom:
      return "living room";
    case RoomType::kBedroom:
      return "bedroom";
    case RoomType::kBathroom:
      return "bathroom";
    case RoomType::kOffice:
      return "office";
    case RoomType::kDiningRoom:
      return "dining room";
  }
  return "room";
}

int FloorPlan::RoomAt(Vec2 p) const {
  // Rooms are listed hallway first; side rooms never overlap it, so the first hit is right.
  for (size_t i = 0; i < rooms.size(); ++i) {
    if (rooms[i].bounds.Contains(p)) return static_cast<int>(i);
  }
  return -1;
}

FloorPlan GenerateFloorPlan(uint64_t seed, const FloorPlanParams& params) {
  std::mt19937_64 rng(seed);
  FloorPlan plan;
  plan.seed = seed;
  std::uniform_int_distribution<int> rooms_per_side(params.min_rooms_per_side,
                                                    params.max_rooms_per_side);
  const int north = rooms_per_side(rng), south = rooms_per_side(rng);
  const int most = std::max(north, south);
  const double length = most * Uniform(rng, 3.4, 4.6);  // hallway length
  const double width = Uniform(rng, 1.2, 1.8);          // hallway width
  const double door = params.door_width;
  plan.rooms.push_back({RoomType::kHallway,
                        "hallway",
                        {{0, 0}, {length, width}},
                        Jitter(FloorOf(RoomType::kHallway), rng)});

  // Every house has a kitchen, a living room, a bathroom and a bedroom; the rest vary.
  std::vector<RoomType> types = {RoomType::kKitchen, RoomType::kLivingRoom, RoomType::kBathroom,
                                 RoomType::kBedroom};
  const RoomType extra[] = {RoomType::kBedroom, RoomType::kOffice, RoomType::kDiningRoom,
                            RoomType::kBedroom, RoomType::kBathroom};
  while (static_cast<int>(types.size()) < north + south) {
    types.push_back(extra[std::uniform_int_distribution<int>(0, 4)(rng)]);
  }
  std::shuffle(types.begin(), types.end(), rng);

  const Rgb wall_colour = Jitter({225, 220, 205}, rng);
  std::vector<double> hallway_north_doors, hallway_south_doors;
  std::map<RoomType, int> count;
  size_t next_type = 0;
  for (int side = 0; side < 2; ++side) {
    const int n = side == 0 ? north : south;
    const std::vector<double> widths = Partition(length, n, rng);
    double x = 0;
    int previous = -1;
    double previous_depth = 0;
    for (int i = 0; i < n; ++i) {
      const RoomType type = types[next_type++];
      const double depth = Uniform(rng, 3.0, type == RoomType::kBathroom ? 3.5 : 5.5);
      Rect r = side == 0 ? Rect{{x, width}, {x + widths[i], width + depth}}
                         : Rect{{x, -depth}, {x + widths[i], 0}};
      const int k = ++count[type];
      const std::string base = RoomTypeName(type);
      static const char* const kOrdinal[] = {"",       "second ", "third ",   "fourth ",
                                             "fifth ", "sixth ",  "seventh ", "eighth "};
      const std::string name = std::string(kOrdinal[std::min(k, 8) - 1]) + base;
      plan.rooms.push_back({type, name, r, Jitter(FloorOf(type), rng)});
      const int index = static_cast<int>(plan.rooms.size()) - 1;
      // A door to the hallway, away from the room's corners.
      const double door_x = Uniform(rng, r.min.x + 0.8, r.max.x - 0.8);
      (side == 0 ? hallway_north_doors : hallway_south_doors).push_back(door_x);
      plan.doors.push_back({{door_x, side == 0 ? width : 0.0}, 0, index});
      // Outer wall, and the wall shared with the previous room (sometimes with a door).
      const double outer_y = side == 0 ? r.max.y : r.min.y;
      AddWall({r.min.x, outer_y}, {r.max.x, outer_y}, {}, door, wall_colour, &plan.walls);
      const double shared = std::min(depth, previous_depth);
      const double y0 = side == 0 ? width : 0.0, sign = side == 0 ? 1.0 : -1.0;
      const double reach = std::max(depth, previous_depth);
      std::vector<double> gaps;
      if (previous >= 0 && shared > 2.0 && std::bernoulli_distribution(0.3)(rng)) {
        const double along = Uniform(rng, 0.8, shared - 0.8);
        gaps.push_back(side == 0 ? y0 + along : -along);
        plan.doors.push_back({{r.min.x, y0 + sign * along}, previous, index});
      }
      Vec2 a{r.min.x, y0}, b{r.min.x, y0 + sign * reach};
      if (side == 1) std::swap(a, b);
      AddWall(a, b, gaps, door, wall_colour, &plan.walls);
      previous = index;
      previous_depth = depth;
      x += widths[i];
    }
    // The last room's far wall.
    const Rect& last = plan.rooms.back().bounds;
    AddWall({last.max.x, last.min.y}, {last.max.x, last.max.y}, {}, door, wall_colour, &plan.walls);
  }
  AddWall({0, width}, {length, width}, hallway_north_doors, door, wall_colour, &plan.walls);
  AddWall({0, 0}, {length, 0}, hallway_south_doors, door, wall_colour, &plan.walls);
  AddWall({0, 0}, {0, width}, {}, door, wall_colour, &plan.walls);
  AddWall({length, 0}, {length, width}, {}, door, wall_colour, &plan.walls);

  plan.bounds = plan.rooms[0].bounds;
  for (const Room& r : plan.rooms) {
    plan.bounds.min = {std::min(plan.bounds.min.x, r.bounds.min.x),
                       std::min(plan.bounds.min.y, r.bounds.min.y)};
    plan.bounds.max = {std::max(plan.bounds.max.x, r.bounds.max.x),
                       std::max(plan.bounds.max.y, r.bounds.max.y)};
  }

  // Furniture: placed by rejection, clear of walls, of each other and of every doorway.
  for (size_t ri = 0; ri < plan.rooms.size(); ++ri) {
    const Room& room = plan.rooms[ri];
    for (const FurnitureSpec& spec : FurnitureOf(room.type)) {
      if (ri == 0 && std::bernoulli_distribution(0.5)(rng)) continue;  // hallways are sparse
      const bool turn = std::bernoulli_distribution(0.5)(rng);
      const Vec2 half = turn ? Vec2{spec.d / 2, spec.w / 2} : Vec2{spec.w / 2, spec.d / 2};
      for (int attempt = 0; attempt < 40; ++attempt) {
        const double margin = 0.15;
        if (room.bounds.Width() < 2 * (half.x + margin) + 0.6 ||
            room.bounds.Height() < 2 * (half.y + margin) + 0.6) {
          break;
        }
        const Vec2 c{
            Uniform(rng, room.bounds.min.x + half.x + margin, room.bounds.max.x - half.x - margin),
            Uniform(rng, room.bounds.min.y + half.y + margin, room.bounds.max.y - half.y - margin)};
        bool ok = true;
        for (const Furniture& f : plan.furniture) {
          ok &= std::abs(f.center.x - c.x) > f.half_size.x + half.x + 0.6 ||
                std::abs(f.center.y - c.y) > f.half_size.y + half.y + 0.6;
        }
        for (const Door& d : plan.doors) {
          ok &= std::abs(d.center.x - c.x) > half.x + 1.0 ||
                std::abs(d.center.y - c.y) > half.y + 1.0;
        }
        // Keep the hallway passable: at most a third of its width taken.
        if (ri == 0) ok &= 2 * half.y < room.bounds.Height() / 3;
        if (!ok) continue;
        plan.furniture.push_back(
            {spec.name, static_cast<int>(ri), c, half, spec.h, Jitter(spec.colour, rng)});
        break;
      }
    }
  }
  return plan;
}

}  // namespace anyact::sim::nav
