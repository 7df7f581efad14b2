#include "sim_clients/planar_nav/instructions.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <string_view>

#include "sim_clients/planar_nav/instruction_grammar.h"
#include "sim_clients/planar_nav/route.h"

namespace anyact::sim::nav {
namespace {

using namespace instruction;

// One instruction at one level of detail: 0 says little more than where to go, 2 nearly every
// turn and landmark, as R2R's annotators range from terse to thorough. Draws come straight from
// mt19937_64, whose output the standard fixes (the std distributions differ between libraries).
class Writer {
 public:
  Writer(const FloorPlan& plan, const Route& route, int detail, std::mt19937_64* gen)
      : plan_(plan),
        route_(route),
        detail_(detail),
        budget_(detail),
        gen_(*gen),
        goal_room_(plan.RoomAt(route.points.back())) {}

  std::string Write() {
    Start();
    int doors = 1;  // hallway doors it may mention
    for (size_t i = 1, m = 0; i <= route_.visits.size(); ++i) {
      const double until = i < route_.visits.size() ? route_.visits[i].s : route_.length + 1;
      for (; m < route_.marks.size() && route_.marks[m].s < until; ++m) {
        const Mark& k = route_.marks[m];
        const double next = m + 1 < route_.marks.size() ? route_.marks[m + 1].s : route_.length;
        if (k.index < 0 && Spend(0, 0.3, 0.8)) OnTurn(k, std::min(next, until) - k.s);
        if (k.index >= 0 && (k.door ? doors-- > 0 && Spend(0, 0.1, 0.4) : Spend(0, 0.2, 0.5))) {
          OnPass(k);
        }
      }
      if (i < route_.visits.size()) OnVisit(i);
    }
    if (clauses_.empty()) Add(goal_room_ == 0 ? "{walk} [down|along] the hallway" : "{ahead}");
    Stop();
    if (Keep(0.03, 0.08, 0.12)) Add("{done}");
    return Pack();
  }

 private:
  size_t Below(size_t n) { return n ? gen_() % n : 0; }
  bool Chance(double p) { return static_cast<double>(gen_() >> 11) * 0x1.0p-53 < p; }
  bool Keep(double brief, double medium, double full) {
    return Chance(detail_ == 0 ? brief : detail_ == 1 ? medium : full);
  }
  // Keep, for an optional clause, while the level of detail has budget for one.
  bool Spend(double brief, double medium, double full) {
    return budget_ > 0 && Keep(brief, medium, full) && budget_-- > 0;
  }
  void Set(char var, std::string value) { vars_[var - 'A'] = std::move(value); }
  void Add(std::string_view text) {  // a template's clauses
    const std::string all = Expand(text);
    for (size_t i = 0, j; i <= all.size(); i = j + 1) {
      j = std::min(all.find(';', i), all.size());
      if (j > i) clauses_.push_back(all.substr(i, j - i));
    }
  }

  std::string Expand(std::string_view text) {
    std::string out;
    for (size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '[') {  // the alternatives at this depth, up to the matching bracket
        std::vector<size_t> cuts = {i};
        size_t j = i;
        for (int depth = 0; j < text.size(); ++j) {
          if (text[j] == '[') ++depth;
          if (text[j] == ']' && --depth == 0) break;
          if (text[j] == '|' && depth == 1) cuts.push_back(j);
        }
        cuts.push_back(j);
        const size_t k = Below(cuts.size() - 1);
        out += Expand(text.substr(cuts[k] + 1, cuts[k + 1] - cuts[k] - 1));
        i = j;
      } else if (text[i] == '{') {
        const size_t j = text.find('}', i);
        const auto slot = Slots().find(text.substr(i + 1, j - i - 1));
        if (slot != Slots().end()) out += Expand("[" + slot->second + "]");
        i = j;
      } else {
        out += text[i] == '$' ? vars_[text[++i] - 'A'] : std::string(1, text[i]);
      }
    }
    return out;
  }

  std::string RoomName(int room, bool canonical = false) {
    if (room == goal_room_) goal_named_ = true;
    const nav::Room& r = plan_.rooms[room];
    if (canonical || !Chance(0.4)) return "the " + r.name;
    // Size where it tells rooms apart: a narrow or long hallway, a tiny or a spacious room.
    const double area = r.bounds.Width() * r.bounds.Height();
    const char* size = room == 0   ? (r.bounds.Height() < 1.5 ? "[narrow |]"
                                      : r.bounds.Width() > 12 ? "[long |]"
                                                              : "")
                       : area < 10 ? "[small |tiny |]"
                       : area > 20 ? "[large |spacious |]"
                                   : "";
    // Synonyms only where the name is the plain type ("second bedroom" stays as it is).
    const bool plain = r.name == RoomTypeName(r.type) && Slots().count(r.name);
    return Expand(std::string("the ") + size + (plain ? "{" + r.name + "}" : r.name));
  }

  std::string ThingName(int index, bool canonical = false) {
    named_.insert(index);
    const Furniture& f = plan_.furniture[index];
    std::string noun =
        !canonical && Chance(0.35) ? Expand("[" + f.name + "|{" + f.name + "}]") : f.name;
    const long same = std::count_if(plan_.furniture.begin(), plan_.furniture.end(),
                                    [&](const Furniture& o) { return o.name == f.name; });
    const double area = 4 * f.half_size.x * f.half_size.y;
    const Named& c = Nearest(f.colour);
    const int shade = (f.colour.r + f.colour.g + f.colour.b) - (c.r + c.g + c.b);
    const std::string colour = c.name;
    const bool bathroom = f.room >= 0 && plan_.rooms[f.room].type == RoomType::kBathroom;
    std::string adjective;
    // A colour most often when the house has several of the thing, where it tells them apart.
    if (Chance(same > 1 ? 0.5 : 0.3)) {
      adjective = std::string(shade > 100    ? "light "
                              : shade < -100 ? "dark "
                                             : "") +
                  Expand(colour == "grey"    ? "[grey|gray]"
                         : colour == "beige" ? "[beige|cream]"
                                             : colour);
    } else if (Chance(0.3)) {
      adjective = Expand(f.height > 1.5      ? "[tall|high]"
                         : f.height < 0.5    ? "[low|short]"
                         : area > 2.5        ? "[large|big]"
                         : area < 0.35       ? "[small|little]"
                         : colour == "brown" ? "[wooden|dark wooden|wood]"
                         : bathroom          ? "porcelain"
                                             : "");
    }
    // Not on a synonym that has its own ("the small table"), nor twice ("the wooden bench").
    if (!adjective.empty() && (noun == f.name || noun.find(' ') == std::string::npos)) {
      noun = adjective + " " + noun;
    }
    return "the " + noun;
  }

  std::string Far(double metres) {
    static const char* const kNumbers[] = {
        "zero",     "one",     "two",     "three",     "four",     "five",     "six",
        "seven",    "eight",   "nine",    "ten",       "eleven",   "twelve",   "thirteen",
        "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen", "twenty"};
    static const char* const kUnits[] = {" feet", " yards", " steps"};
    if (metres < 1.5) return " " + Expand("{short}");
    // Feet, yards or paces of 0.7 m while the number stays small, else metres.
    const long counts[] = {std::lround(metres * 3.28), std::lround(metres * 1.09),
                           std::lround(metres / 0.7)};
    const std::string about = " " + Expand("{about}") + " ";
    const size_t unit = Below(5);
    if (unit < 3 && counts[unit] <= 20) return about + kNumbers[counts[unit]] + kUnits[unit];
    return about + kNumbers[std::min(std::lround(metres), 20L)] + " " + Expand("{units}");
  }

  void SetTurn(double angle, bool initial = false) {  // $T and $D
    const double a = std::abs(angle);
    Set('D', angle > 0 ? "left" : "right");
    Set('T', Expand(a > 135 * kDeg   ? "{around}"
                    : initial        ? "{face}"
                    : a < 55 * kDeg  ? "{slight}"
                    : a > 120 * kDeg ? "{sharp}"
                                     : "{turn}"));
  }

  void Start() {
    const double a = std::abs(route_.initial);
    if (a > 45 * kDeg && Keep(0.35, 0.6, 1)) {
      SetTurn(route_.initial, true);
      Add("{initial}");
    }
    if (route_.points.size() < 2) return;
    // Furniture just behind the start orients the reader: "walk away from the bed".
    const Vec2 start = route_.points[0], dir = route_.points[1] - start;
    for (size_t f = 0; f < plan_.furniture.size(); ++f) {
      const Vec2 c = plan_.furniture[f].center;
      if (static_cast<int>(f) == route_.stop || Distance(c, start) > 1.3 ||
          Dot(dir, start - c) <= 0)
        continue;
      if (Spend(0, 0.15, 0.3)) Set('L', ThingName(f)), Add("{away}");
      break;
    }
    const double first = route_.visits.size() > 1 ? route_.visits[1].s : route_.length;
    if (a < 45 * kDeg && first > 2.5 && Spend(0, 0.15, 0.25)) {
      Set('F', Chance(0.5) ? Far(first) : "");
      Add("{ahead}");
    }
  }

  void OnTurn(const Mark& t, double run) {
    SetTurn(t.angle);
    int near = -1;  // a landmark at the corner: "turn left at the sofa"
    double best = kPassReach;
    for (size_t f = 0; f < plan_.furniture.size(); ++f) {
      const double d = Distance(plan_.furniture[f].center, t.at);
      if (d < best && !named_.count(f) && static_cast<int>(f) != route_.stop) best = d, near = f;
    }
    Set('F', Chance(0.5) ? Far(run) : "");
    if (near >= 0 && Chance(0.5)) return Set('L', ThingName(near)), Add("{corner}");
    Add(run > 2.5 && Keep(0, 0.15, 0.3) ? "{onward}" : "$T");
  }

  void OnPass(const Mark& p) {
    Set('S', p.left ? "left" : "right");
    if (p.door) return Set('R', RoomName(plan_.doors[p.index].room_b)), Add("{door_pass}");
    if (!named_.count(p.index)) Set('L', ThingName(p.index)), Add("{pass}");
  }

  void OnVisit(size_t i) {
    const std::vector<Visit>& v = route_.visits;
    const int room = v[i].room, prev = v[i - 1].room;
    const bool last = i + 1 == v.size();
    const double stay = (last ? route_.length : v[i + 1].s) - v[i].s;  // metres in this room
    // Into the hallway the turn that counts is the one after the door ("exit, turn left down the
    // hall"); into a room, the one before it ("turn left into the kitchen").
    const double angle = room == 0 ? v[i].after : v[i].before;
    const bool turn = std::abs(angle) > kTurn;
    bool say_turn = turn && Keep(0, 0.4, 1);
    SetTurn(angle);
    Set('R', RoomName(room));
    if (i == 1 && prev != 0 && Keep(0.6, 0.9, 1)) {
      Set('P', RoomName(prev));
      // Openers end in a comma, which Pack joins straight onto the next clause; "from the
      // kitchen, ..." only opens an instruction.
      Add(!Chance(0.25) ? "{leave}" : clauses_.empty() ? "[{exited}|{opener}]" : "{exited}");
    }
    const Rect& hall = plan_.rooms[0].bounds;
    if (room == 0) {
      if (!say_turn && !Keep(0.1, 0.3, 0.8)) return;
      const int next = last ? -1 : v[i + 1].room;
      for (const Door& d : plan_.doors) {  // the next room's door right across the hallway
        if (d.room_a == 0 && d.room_b == next && std::abs(d.center.x - v[i].at.x) < 1.2) {
          return Add("{cross}");
        }
      }
      const Vec2 leave = route_.At(v[i].s + stay);
      const bool end = leave.x - hall.min.x < 1.5 || hall.max.x - leave.x < 1.5;
      Set('F', stay < 4 || !Keep(0, 0.15, 0.2) ? "" : end ? " " + Expand("{end}") : Far(stay));
      return Add(say_turn ? "{hall_turn}" : stay > 0.6 * hall.Width() ? "{hall_long}" : "{hall}");
    }
    if (!last) {
      if (Keep(0.3, 0.7, 0.9)) Add("{through}");
      return;
    }
    if (!Keep(0.5, 0.6, 1)) return;  // the stop names the room or its landmark anyway
    int door = -1;  // the room's door from the hallway, when the path comes from there
    for (size_t d = 0; d < plan_.doors.size(); ++d) {
      if (prev == 0 && plan_.doors[d].room_a == 0 && plan_.doors[d].room_b == room) door = d;
    }
    int kind = static_cast<int>(Below(door >= 0 ? 4 : 3));
    if (kind == 0 && !turn) kind = 1;
    std::string text = kind == 0 ? "{into_turn}" : kind == 2 ? "{into_until}" : "{into}";
    say_turn = say_turn && kind != 0;
    if (kind == 3) {
      // Which door on the hallway's wall, counted from where the path came into the hallway.
      const Door& d = plan_.doors[door];
      const Vec2 from = v[i - 1].at;
      const double dir = d.center.x > from.x ? 1 : -1, dx = std::abs(d.center.x - from.x);
      int ordinal = 1, beyond = 0;
      for (const Door& o : plan_.doors) {
        if (o.room_a != 0 || std::abs(o.center.y - d.center.y) > 1e-6) continue;  // other wall
        ordinal += (o.center.x - from.x) * dir > 0.45 && (d.center.x - o.center.x) * dir > 0.45;
        beyond += (o.center.x - d.center.x) * dir > 0.45;
      }
      static const char* const kOrdinals[] = {"", "first", "second", "third", "fourth", "fifth"};
      Set('O', beyond == 0 && ordinal > 1 && Chance(0.4) ? Expand("{last}")
                                                         : kOrdinals[std::min(ordinal, 5)]);
      Set('S', (d.center.y > hall.Center().y) == (dir > 0) ? "left" : "right");
      Set('A', dx > 0.4 ? "diagonally across" : Expand("{across}"));
      text = dx < 1.2                                  ? "{door_across}"
             : ordinal == 1 && dx < 2.5 && Chance(0.4) ? "{door_next}"
                                                       : "{door_nth}";
      say_turn = say_turn && dx < 1.2;  // the side of the door says which way to turn
    }
    Add(say_turn ? "$T [and|then] " + text : text);
  }

  // Where in the goal room to stop when no landmark is near: "stop in the middle of the office".
  std::string RoomStop(Vec2 goal) {
    const Rect& b = plan_.rooms[goal_room_].bounds;
    const double wx = std::min(goal.x - b.min.x, b.max.x - goal.x);
    const double wy = std::min(goal.y - b.min.y, b.max.y - goal.y);
    bool at_door = false;
    for (const Door& d : plan_.doors) {
      if (d.room_a != goal_room_ && d.room_b != goal_room_) continue;
      if (goal_room_ == 0 && Distance(d.center, goal) < 1.2) {
        return Set('Y', RoomName(d.room_b)), "{outside}";
      }
      at_door = at_door || Distance(d.center, goal) < 1.4;
    }
    if (goal_room_ == 0) {
      return wx < 1.5                                            ? "{hall_end}"
             : std::abs(goal.x - b.Center().x) < 0.2 * b.Width() ? "{hall_middle}"
                                                                 : "{hall_stop}";
    }
    if (wx < 1.0 && wy < 1.0) return "{corner_stop}";
    if (Distance(goal, b.Center()) < 0.25 * std::min(b.Width(), b.Height()) + 0.3)
      return "{middle}";
    if (at_door) return "{inside}";
    return std::min(wx, wy) < 0.7 ? "{wall}" : "{room_stop}";
  }

  void Stop() {
    const Vec2 goal = route_.points.back(), dir = FromAngle(route_.final_heading);
    if (goal_room_ < 0) return Add("{stop} there");
    const bool named = goal_named_;
    Set('G', RoomName(goal_room_, true));  // the goal is always named plainly
    if (route_.stop < 0) return Add(RoomStop(goal));
    // Where the goal is relative to the landmark decides which relations are true of it.
    const Furniture& f = plan_.furniture[route_.stop];
    const Vec2 to = f.center - goal, half = f.half_size;
    const double gap =
        std::hypot(std::max(std::abs(to.x) - half.x, 0.0), std::max(std::abs(to.y) - half.y, 0.0));
    const bool x_long = half.x > half.y, left = Cross(dir, to) > 0;
    const double along = std::abs(x_long ? to.x : to.y), across = std::abs(x_long ? to.y : to.x);
    const double long_half = std::max(half.x, half.y), short_half = std::min(half.x, half.y);
    const double facing = Dot(dir, to) / std::max(Norm(to), 1e-9);
    std::string rels = gap < 0.8 ? "{close}" : "{near}";
    if (along > long_half && across < short_half + 0.3 && long_half > 0.6 &&
        long_half > 1.2 * short_half) {
      rels += f.name == "bed" ? "|at the foot of" : "|at the end of";
    }
    if (facing > 0.7) rels += "|{before}";
    if (facing < -0.7) rels += "|{after}";
    if (std::abs(facing) < 0.6) rels += left ? "|to the right of" : "|to the left of";
    Set('X', Expand("[" + rels + "]"));
    Set('S', left ? "left" : "right");
    int between = -1;  // a landmark on the goal's other side: "between the bed and the desk"
    for (size_t g = 0; g < plan_.furniture.size(); ++g) {
      const Vec2 c = plan_.furniture[g].center;
      if (plan_.furniture[g].room == goal_room_ && static_cast<int>(g) != route_.stop &&
          Distance(c, goal) < kStopReach && Dot(c - goal, to) < 0) {
        between = g;
      }
    }
    Set('L', ThingName(route_.stop, true));
    if (between >= 0 && Chance(0.3)) return Set('M', ThingName(between)), Add("{between}");
    std::string options = "{at}|{at}|{at}|{at}";
    if (std::abs(facing) < 0.6) options += "|{beside}";
    if (!named && goal_room_ > 0) options += "|{in}";
    Add("[" + options + "]");
  }

  // Clauses into 1-4 sentences, as R2R's; "after exiting x," joins straight onto what follows.
  std::string Pack() {
    std::string out;
    const size_t n = clauses_.size();
    for (size_t i = 0, sentences = 0; i < n; ++sentences) {
      const size_t slots = 4 - std::min<size_t>(sentences, 3);
      size_t take = std::min(std::max<size_t>(1 + Below(3), (n - i + slots - 1) / slots), n - i);
      while (i + take < n && clauses_[i + take - 1].back() == ',') ++take;
      std::string s;
      if (sentences > 0 && Chance(0.1)) {
        s = Expand(i + take == n ? "[finally, |then |after that, |now ]"
                                 : "[then |next, |after that, ]");
      }
      for (size_t k = i; k < i + take; ++k) {
        if (k > i && clauses_[k - 1].back() == ',') s += " ";
        if (k > i && clauses_[k - 1].back() != ',') {
          s += Expand(k + 1 == i + take ? "[ and|, then| then|, and] " : "[,| and|, then] ");
        }
        s += clauses_[k];
      }
      s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
      out += (out.empty() ? "" : " ") + s + ".";
      i += take;
    }
    return out;
  }

  const FloorPlan& plan_;
  const Route& route_;
  const int detail_;
  int budget_;  // optional clauses (turns, landmarks passed) it may still add
  std::mt19937_64& gen_;
  const int goal_room_;
  bool goal_named_ = false;
  std::set<int> named_;   // furniture already named: each is named once
  std::string vars_[26];  // $A..$Z
  std::vector<std::string> clauses_;
};

}  // namespace

std::vector<std::string> GenerateInstructions(const FloorPlan& plan, const std::vector<Vec2>& path,
                                              double start_yaw, uint64_t seed,
                                              const InstructionParams& params) {
  std::vector<std::string> out;
  if (path.empty()) return out;
  const Route route = Analyse(plan, path, start_yaw);
  std::mt19937_64 gen(seed);
  // One terse, one middling and one thorough phrasing in every three, in a seeded order.
  int levels[3] = {0, 1, 2};
  for (int i = 2; i > 0; --i) std::swap(levels[i], levels[gen() % (i + 1)]);
  for (int i = 0; i < params.count; ++i) {
    std::string text;
    for (int attempt = 0; attempt < 20; ++attempt) {
      text = Writer(plan, route, levels[i % 3], &gen).Write();
      if (std::find(out.begin(), out.end(), text) == out.end()) break;
    }
    out.push_back(text);
  }
  return out;
}

std::vector<std::string> Words(const std::string& instruction) {
  std::vector<std::string> words;
  std::string word;
  auto flush = [&] {  // apostrophes belong inside words ("you're"), not around them as quotes
    const size_t a = word.find_first_not_of('\''), b = word.find_last_not_of('\'');
    if (a != std::string::npos) words.push_back(word.substr(a, b - a + 1));
    word.clear();
  };
  for (char c : instruction) {
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '\'') {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      flush();
    }
  }
  flush();
  return words;
}

}  // namespace anyact::sim::nav
