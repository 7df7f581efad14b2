#pragma once
// Procedural houses: named rooms along a hallway, walls with doorways, furniture landmarks with
// colours and heights. Sizes follow real homes (rooms 3-5.5 m, doors 0.9 m), so VLN-CE's 3 m
// success radius means what it means there. Same seed, same house.

#include <cstdint>
#include <string>
#include <vector>

#include "sim_clients/planar_nav/geometry.h"

namespace anyact::sim::nav {

enum class RoomType { kHallway, kKitchen, kLivingRoom, kBedroom, kBathroom, kOffice, kDiningRoom };
const char* RoomTypeName(RoomType type);  // "living room"

struct Room {
  RoomType type = RoomType::kHallway;
  std::string name;  // "bedroom", or "second bedroom" when a house has two
  Rect bounds;
  Rgb floor;
};

// A wall segment; doorways are gaps between segments.
struct Wall {
  Vec2 a, b;
  Rgb colour;
};

struct Door {
  Vec2 center;
  int room_a = -1, room_b = -1;  // the rooms it joins
};

struct Furniture {
  std::string name;  // "bed", "sofa", ...
  int room = -1;
  Vec2 center;
  Vec2 half_size;     // metres, axis-aligned in the room
  double height = 0;  // metres above the floor
  Rgb colour;
};

struct FloorPlan {
  uint64_t seed = 0;
  std::vector<Room> rooms;  // rooms[0] is the hallway
  std::vector<Wall> walls;
  std::vector<Door> doors;
  std::vector<Furniture> furniture;
  Rect bounds;
  // The room containing p, or -1 outside the house.
  int RoomAt(Vec2 p) const;
};

struct FloorPlanParams {
  double wall_height = 2.5;  // metres
  double door_width = 0.9;   // metres
  int min_rooms_per_side = 2;
  int max_rooms_per_side = 4;
};

FloorPlan GenerateFloorPlan(uint64_t seed, const FloorPlanParams& params = {});

}  // namespace anyact::sim::nav
