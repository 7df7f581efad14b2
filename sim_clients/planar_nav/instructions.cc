#include "sim_clients/planar_nav/instructions.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <string_view>

namespace anyact::sim::nav {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kTurn = 30 * kDeg;   // a heading change above this is a turn
constexpr double kCornerMerge = 1.0;  // corners within this span are one turn (a doorway's jambs)
constexpr double kPassReach = 1.5;    // furniture whose centre is this close to the path is passed
constexpr double kStopReach = 2.5;    // the stop landmark is at most this far from the goal
constexpr double kAttach = 1.5;       // a turn this close to a doorway is "turn left into"

// The phrasing, kept apart from the code that decides what is true of a path. "key: a|b" is a
// slot and {key} one of its alternatives (a key may take several lines); [a|b] picks inline, $X
// is variable X, ';' ends a clause. Room and furniture names are keys for their synonyms.
// Repeats weight the plain words, which annotators use most.
constexpr std::string_view kGrammar = R"(
walk: walk|walk|walk|go|go|head|move|proceed|continue|make your way|keep walking|carry on
walk: keep going|travel|advance
stop: stop|stop|stop|wait|wait|halt|stop and wait|come to a stop|stand|pause|stay|remain
stop: stand still|come to a halt|be sure to stop|stop moving
exit: exit|leave|walk out of|go out of|step out of|get out of|head out of|depart
enter: enter|go into|walk into|step into|head into|continue into|make your way into
enter: go through the doorway into|walk through the door into|pass through the entrance of|duck into
door: door|doorway|entrance|entryway|opening|threshold
side: on your $S|to your $S|on the $S|on your $S hand side|to the $S
straight: straight|forward|straight ahead|ahead|directly forward|onward
reach: until you reach|until you get to|until you come to|until you arrive at
done: wait there|that is your goal|you have arrived|you're done|this is your destination
done: you have reached your destination|that's where you stop|you made it|stop there|wait here
done: you are finished|this is the spot|your goal is here|you've arrived
around: turn around|turn all the way around|turn yourself around|spin around|turn back around
slight: bear $D|veer $D|turn slightly $D|curve $D|take a slight $D|go slightly $D
slight: bear a bit to the $D
sharp: make a sharp $D|turn sharply $D|take a hard $D|turn hard $D
turn: turn $D|make a $D|take a $D|hang a $D|turn to your $D|go $D|swing $D|hook a $D
turn: make a $D turn|head $D
face: turn $D|turn to your $D|face $D|rotate to your $D|pivot to the $D|make a $D
initial: $T|$T|$T|$T|$T|$T|$T|immediately $T
away: {walk} away from $L|leave $L behind you|with your back to $L, {walk} {straight}
ahead: {walk} {straight}$F
corner: $T at $L|$T by $L|$T next to $L|$T when you reach $L|$T in front of $L
onward: $T and {walk} {straight}$F|$T then {walk} {straight}$F
short: a few steps|a couple of steps|a short way|a little
about: about|roughly|around|for about|approximately|nearly|almost
units: meters|metres|meters
leave: {exit} $P|{exit} $P|{exit} $P|{exit} $P through the {door}|{exit} $P by the door
exited: after exiting $P,|after leaving $P,|as you exit $P,|once you leave $P,
exited: once you are out of $P,
opener: from $P,|starting in $P,
cross: {walk} across $R|{walk} straight across $R|cross $R|traverse $R
end: to the end|all the way to the end|until the end|to the far end
hall_turn: $T into $R$F|$T down $R$F|$T along $R$F
hall_long: {walk} down $R$F|{walk} along $R$F|follow $R$F|{walk} the [whole |]length of $R$F
hall: {walk} into $R$F|{walk} out into $R$F|{walk} down $R$F|{walk} along $R$F|follow $R$F
through: walk through $R|go through $R|pass through $R|cut through $R|head through $R
into_turn: $T into $R
into: {enter} $R
into_until: {walk} {reach} $R|{walk} straight {reach} $R|{walk} forward {reach} $R
door_across: {walk} through the door $A|{walk} through the door $A into $R|enter $R $A
across: across the hall|opposite|directly across
door_next: [take|enter|go through] the door to your immediate $S[| into $R]
door_nth: [take|go through|walk through|enter|go into|use] the $O door {side}[| into $R]
last: last|very last
door_pass: [pass|walk past|go past|continue past] [the door to $R|$R|the entrance to $R][| {side}]
door_pass: do not enter $R|don't go into $R|ignore the door to $R|skip the door to $R
pass: {walk} past $L|{walk} past $L {side}|pass $L {side}|keep $L {side}|{see} $L {side}
pass: {walk} by $L|{walk} alongside $L|{walk} beside $L
pass: after passing $L,|once you pass $L,|when you pass $L,
see: you will see|you'll see|you should see|you will pass|you will notice
outside: {stop} in $G [just outside|outside|by the door to|in front of the door to] $Y
hall_end: {stop} at the end of $G|{stop} at the far end of $G
hall_middle: {stop} halfway down $G|{stop} in the middle of $G
hall_stop: {stop} in $G|{stop} partway down $G
corner_stop: {stop} in the corner of $G|{stop} in a corner of $G
middle: {stop} in the middle of $G|{stop} in the center of $G
wall: {stop} [against|by|next to] the wall [of|in] $G
inside: {stop} just inside the door of $G|{stop} just inside $G|{stop} right after you enter $G
inside: {stop} as soon as you enter $G
room_stop: {stop} in $G|{stop} inside $G|{stop} once you are inside $G|{stop} once you are in $G
close: next to|by|beside|at|right next to|adjacent to
near: near|close to|not far from
before: in front of|facing|right in front of|just before
after: just past|on the other side of
at: {stop} $X $L in $G|[stop|wait] [once you reach|when you get to|as soon as you reach] $L
at: [{walk} to|{walk} up to|{walk} over to|approach|navigate to] $L and [stop|wait] there
at: {walk} [towards|toward|up to] $L;{stop} $X it|[stop|wait] once you are standing $X $L
at: {stop} $X $L|{stop} $X $L
beside: {stop} with $L on your $S|{stop} with $L to your $S
in: once you are in $G, {stop} $X $L|once inside $G, {stop} $X $L|after entering $G, {stop} $X $L
between: {stop} between $L and $M
hallway: hall|corridor|passage|hallway|passageway
living room: lounge|family room|den|sitting room|tv room|living room
bathroom: restroom|washroom|bathroom
office: study|home office|office
dining room: dining area|dining room
sofa: couch|settee
fridge: refrigerator|fridge freezer
counter: kitchen counter|countertop|worktop
tv stand: tv|television|tv cabinet|media console|entertainment center
plant: potted plant|houseplant|plant pot|indoor plant
wardrobe: closet|armoire|clothes closet
nightstand: bedside table|night table|side table|bedside cabinet
bathtub: tub|bath
sink: basin|washbasin|vanity
desk: work desk|writing desk|computer desk
bookshelf: bookcase|shelves|bookshelves|shelving unit
office chair: desk chair|swivel chair|computer chair|rolling chair
dining table: dinner table|long table|dining room table
cabinet: sideboard|cupboard|buffet|china cabinet
kitchen table: breakfast table|small table
coffee table: center table|low table|cocktail table
bench: seat|wooden bench
bed: double bed
toilet: toilet bowl
)";

// Slot name -> its alternatives, parsed once from kGrammar.
const std::map<std::string, std::string, std::less<>>& Slots() {
  static const auto* slots = [] {
    auto* m = new std::map<std::string, std::string, std::less<>>;
    for (size_t i = 0, j; i < kGrammar.size(); i = j + 1) {
      j = std::min(kGrammar.find('\n', i), kGrammar.size());
      const std::string_view line = kGrammar.substr(i, j - i);
      const size_t colon = line.find(": ");
      if (colon == std::string_view::npos) continue;
      std::string& options = (*m)[std::string(line.substr(0, colon))];
      options += (options.empty() ? "" : "|") + std::string(line.substr(colon + 2));
    }
    return m;
  }();
  return *slots;
}

struct Named {
  const char* name;
  int r, g, b;
};
constexpr Named kPalette[] = {
    {"red", 200, 40, 40},     {"blue", 50, 80, 180},    {"green", 50, 150, 50},
    {"white", 245, 245, 245}, {"black", 25, 25, 25},    {"brown", 120, 75, 40},
    {"grey", 128, 128, 128},  {"yellow", 230, 210, 50}, {"purple", 130, 60, 160},
    {"beige", 220, 205, 170}, {"orange", 240, 140, 30}, {"pink", 240, 150, 180}};

const Named& Nearest(Rgb c) {
  auto d2 = [&](const Named& p) {
    return (c.r - p.r) * (c.r - p.r) + (c.g - p.g) * (c.g - p.g) + (c.b - p.b) * (c.b - p.b);
  };
  return *std::min_element(std::begin(kPalette), std::end(kPalette),
                           [&](const Named& a, const Named& b) { return d2(a) < d2(b); });
}

double Wrap(double a) { return std::remainder(a, 2 * std::numbers::pi); }

struct Mark {       // something along the path: a turn, or furniture or a hallway door beside it
  double s, angle;  // arc length; for a turn, the heading change (positive = left)
  int index;        // the furniture or door; -1 for a turn
  bool left, door;  // which side it is on; a door rather than furniture
  Vec2 at;
};
struct Visit {  // a room entered at arc length s
  int room;
  double s;
  Vec2 at;
  double before, after;  // heading changes just before and after the threshold
};

// What an instruction can say about a path, worked out once for all its phrasings.
struct Route {
  std::vector<Vec2> points;
  std::vector<double> arc, heading;  // arc length at each point, heading of each segment
  double length = 0, initial = 0, final_heading = 0;  // initial: relative to the start yaw
  std::vector<Mark> marks;                            // turns and landmarks, by arc length
  std::vector<Visit> visits;
  int stop = -1;  // the furniture to stop at; -1 describes the goal room instead

  Vec2 At(double s) const {
    size_t i = 1;
    while (i + 1 < points.size() && s > arc[i]) ++i;
    if (points.size() < 2) return points.front();
    const double t = std::clamp((s - arc[i - 1]) / (arc[i] - arc[i - 1]), 0.0, 1.0);
    return points[i - 1] + (points[i] - points[i - 1]) * t;
  }
  double Change(double s0, double s1) const {  // heading change over the corners in (s0, s1]
    double a = 0;
    for (size_t i = 1; i < heading.size(); ++i) {
      if (arc[i] > s0 && arc[i] <= s1) a += Wrap(heading[i] - heading[i - 1]);
    }
    return a;
  }
  // Marks landmark c (furniture or door) when the path passes within reach of it, away from its
  // ends (what is at the start or the goal is not passed).
  void Beside(const FloorPlan& plan, Vec2 c, int index, bool door, double reach) {
    Mark best{0, 0, index, false, door, c};
    double distance = reach;
    for (size_t i = 1; i < points.size(); ++i) {
      const Vec2 a = points[i - 1], ab = points[i] - a;
      const double t = std::clamp(Dot(c - a, ab) / Dot(ab, ab), 0.0, 1.0);
      if (Distance(c, a + ab * t) > distance) continue;
      distance = Distance(c, a + ab * t);
      best.s = arc[i - 1] + t * (arc[i] - arc[i - 1]);
      best.left = Cross(ab, c - a) > 0;
    }
    const bool in_hall = !door || plan.RoomAt(At(best.s)) == 0;  // doors are passed in the hall
    if (distance < reach && in_hall && best.s > 0.5 && best.s < length - (door ? 0.5 : 1)) {
      marks.push_back(best);
    }
  }
};

Route Analyse(const FloorPlan& plan, const std::vector<Vec2>& path, double start_yaw) {
  Route r;
  for (Vec2 p : path) {
    if (r.points.empty() || Distance(p, r.points.back()) > 1e-6) r.points.push_back(p);
  }
  r.arc.push_back(0);
  for (size_t i = 1; i < r.points.size(); ++i) {
    const Vec2 d = r.points[i] - r.points[i - 1];
    r.arc.push_back(r.arc.back() + Norm(d));
    r.heading.push_back(std::atan2(d.y, d.x));
  }
  r.length = r.arc.back();
  r.initial = r.heading.empty() ? 0 : Wrap(r.heading[0] - start_yaw);
  r.final_heading = r.heading.empty() ? start_yaw : r.heading.back();
  // Rooms every 0.25 m; a run under 0.5 m mid-path is a cut corner, not a visit.
  std::vector<std::pair<int, double>> runs;  // room, arc length where it starts
  std::vector<int> samples;
  const int n = std::max(1, static_cast<int>(std::ceil(r.length / 0.25)));
  for (int k = 0; k <= n; ++k) {
    const int room = plan.RoomAt(r.At(r.length * k / n));
    if (room >= 0 && !runs.empty() && runs.back().first == room) ++samples.back();
    if (room < 0 || (!runs.empty() && runs.back().first == room)) continue;
    runs.push_back({room, r.length * k / n});
    samples.push_back(1);
  }
  for (size_t k = 0; k < runs.size(); ++k) {
    if (k > 0 && k + 1 < runs.size() && samples[k] < 2) continue;
    if (!r.visits.empty() && r.visits.back().room == runs[k].first) continue;
    // The exact threshold, between the last sample outside and the first inside.
    double lo = std::max(runs[k].second - 0.25, 0.0), s = runs[k].second;
    for (int it = 0; k > 0 && it < 10; ++it) {
      (plan.RoomAt(r.At((lo + s) / 2)) == runs[k].first ? s : lo) = (lo + s) / 2;
    }
    r.visits.push_back(
        {runs[k].first, s, r.At(s), r.Change(s - kAttach, s), r.Change(s, s + kAttach)});
  }
  // Corners within a short span are one turn: a path rounds both jambs of a doorway. A turn at a
  // doorway belongs to the room change ("turn left into the hallway"), a sidestep in the first
  // metre to facing the way to go.
  for (size_t i = 1, j; i < r.heading.size(); i = j + 1) {
    double angle = Wrap(r.heading[i] - r.heading[i - 1]);
    for (j = i; j + 1 < r.heading.size() && r.arc[j + 1] - r.arc[i] < kCornerMerge; ++j) {
      angle += Wrap(r.heading[j + 1] - r.heading[j]);
    }
    const double s = (r.arc[i] + r.arc[j]) / 2;
    const bool at_door =
        std::any_of(r.visits.begin() + std::min<size_t>(1, r.visits.size()), r.visits.end(),
                    [&](const Visit& v) { return std::abs(v.s - s) < kAttach; });
    if (i == 1 && s < 0.75)
      r.initial = Wrap(r.initial + angle);
    else if (std::abs(angle) > kTurn && !at_door)
      r.marks.push_back({s, angle, -1, false, false, r.At(s)});
  }
  const Vec2 goal = r.points.back();
  double nearest = kStopReach;
  for (size_t f = 0; f < plan.furniture.size(); ++f) {
    const double d = Distance(plan.furniture[f].center, goal);
    if (plan.furniture[f].room == plan.RoomAt(goal) && d <= nearest) nearest = d, r.stop = f;
  }
  for (size_t f = 0; f < plan.furniture.size(); ++f) {
    if (static_cast<int>(f) != r.stop)
      r.Beside(plan, plan.furniture[f].center, f, false, kPassReach);
  }
  // Hallway doors of rooms the path does not enter ("pass the bathroom on your left").
  for (size_t d = 0; d < plan.doors.size(); ++d) {
    const Door& door = plan.doors[d];
    if (door.room_a == 0 && std::none_of(r.visits.begin(), r.visits.end(),
                                         [&](const Visit& v) { return v.room == door.room_b; })) {
      r.Beside(plan, door.center, d, true, plan.rooms[0].bounds.Height() + 0.3);
    }
  }
  std::stable_sort(r.marks.begin(), r.marks.end(),
                   [](const Mark& a, const Mark& b) { return a.s < b.s; });
  return r;
}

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

const char* ColourName(Rgb c) { return Nearest(c).name; }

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
