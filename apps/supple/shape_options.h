#pragma once
// The generator's share options, shared by the commands that generate shapes (generate, train):
// each --*-share F draws a share F of the shapes of one kind from a random stream of its own,
// so the other shapes of a run do not change (README, "Training shapes").
#include <CLI/CLI.hpp>

#include "synth/shape_source.h"

namespace supple::cli {

inline void add_shape_share_options(CLI::App* cmd, ShapeSourceOptions& s) {
  const auto share = [cmd](const char* name, double& value, const char* what) {
    cmd->add_option(name, value, what)->check(CLI::Range(0.0, 1.0));
  };
  share("--stylised-share", s.stylised_share, "bodies: share of stylised game characters (large head, short limbs)");
  share("--chibi-share", s.chibi_share, "bodies: share of chibi characters (bind pose, very large head, short thick limbs)");
  share("--clothed-share", s.clothed_share, "bodies: share wearing MakeHuman clothes (suit, shoes, hat)");
  share("--hair-share", s.hair_share, "bodies: share with hair (a cap over the head; long hair, a ponytail or buns)");
  share("--splayed-share", s.splayed_share, "hands: share drawn open with the fingers splayed wide (8-15 degrees apart)");
  share("--bushy-tail-share", s.bushy_tail_share, "quadrupeds: share of animals with a bushy tail (a fox's brush)");
  share("--stocky-share", s.stocky_share, "quadrupeds: share of stocky animals (short thick legs, thick torso, large head)");
  share("--varied-share", s.varied_share,
        "quadrupeds: share with proportions beyond the breeds (each up to 1.45 times larger or smaller); "
        "hands: share with fingers 0.9-1.3 times as long against the palm");
  share("--tail-carriage-share", s.tail_carriage_share,
        "quadrupeds: share whose tail hangs (a horse's) or curls up over the back (a Shiba's), half each");
}

}  // namespace supple::cli
