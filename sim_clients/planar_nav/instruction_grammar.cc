#include "sim_clients/planar_nav/instruction_grammar.h"

#include <algorithm>
#include <string_view>

#include "sim_clients/planar_nav/instructions.h"

namespace anyact::sim::nav {
namespace instruction {
namespace {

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

}  // namespace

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

namespace {

constexpr Named kPalette[] = {
    {"red", 200, 40, 40},     {"blue", 50, 80, 180},    {"green", 50, 150, 50},
    {"white", 245, 245, 245}, {"black", 25, 25, 25},    {"brown", 120, 75, 40},
    {"grey", 128, 128, 128},  {"yellow", 230, 210, 50}, {"purple", 130, 60, 160},
    {"beige", 220, 205, 170}, {"orange", 240, 140, 30}, {"pink", 240, 150, 180}};

}  // namespace

const Named& Nearest(Rgb c) {
  auto d2 = [&](const Named& p) {
    return (c.r - p.r) * (c.r - p.r) + (c.g - p.g) * (c.g - p.g) + (c.b - p.b) * (c.b - p.b);
  };
  return *std::min_element(std::begin(kPalette), std::end(kPalette),
                           [&](const Named& a, const Named& b) { return d2(a) < d2(b); });
}

}  // namespace instruction

using instruction::Nearest;

const char* ColourName(Rgb c) { return Nearest(c).name; }

}  // namespace anyact::sim::nav
