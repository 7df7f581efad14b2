# The shipped models' small fixed evaluations: tests/integration/models/shipped_models_test runs
# `anyact eval offline --models models/<models> --embodiment <embodiment> <args> --temperature 0
# --workers 2` for each row and expects at least `successes` - `slack` of `episodes`. The
# successes were measured with that command when the models were trained; slack allows for
# floating-point differences between machines. Rows with `slow: true` run under the slow label;
# the others (five or six episodes each, chosen so that the check can fail) in the default run.
checks:
  - {models: default, embodiment: arm7,
     args: [--suite, spatial, --tasks, "0", "1", "2", "3", "4", --trials, "1"],
     episodes: 5, successes: 5, slack: 1}
  # Goal tasks 2, 4 and 7 on their first two states: 4 of 6, so the check can fail both ways.
  - {models: default, embodiment: arm6,
     args: [--suite, goal, --tasks, "2", "4", "7", --trials, "2"],
     episodes: 6, successes: 4, slack: 1}
  # Navigation episodes 18-23 of val_unseen: the first 18 it fails, so these give the check room
  # to fail both ways.
  - {models: default, embodiment: planar_nav,
     args: [--nav, val_unseen, --nav-scale, "0.05", --tasks, "18", "19", "20", "21", "22", "23",
            --oracle-stop],
     episodes: 6, successes: 5, slack: 1}
  # The robot added through the template (docs/adding-a-robot.md), its decoder on the frozen policy.
  - {models: default, embodiment: diff_drive,
     args: [--nav, val_unseen, --nav-scale, "0.05", --tasks, "5", "6", "7", "8", "9", --oracle-stop],
     episodes: 5, successes: 4, slack: 1}
  # Direct BC on the frozen backbone (train bc, L2, 15000 steps), the baseline.
  - {models: bc_arm7, embodiment: arm7,
     args: [--suite, spatial, --tasks, "0", "1", "2", "3", "4", --trials, "1"],
     episodes: 5, successes: 4, slack: 1}
  # The larger rows.
  - {models: default, embodiment: arm7, args: [--suite, spatial, --trials, "1"],
     episodes: 10, successes: 8, slack: 1, slow: true}
  - {models: default, embodiment: arm6, args: [--suite, goal, --trials, "1"],
     episodes: 10, successes: 2, slack: 1, slow: true}
  - {models: default, embodiment: planar_nav,
     args: [--nav, val_unseen, --nav-scale, "0.05", --tasks, "18", "19", "20", "21", "22", "23",
            "24", "25", "26", "27", "28", "29", --oracle-stop],
     episodes: 12, successes: 10, slack: 1, slow: true}
  - {models: default, embodiment: diff_drive,
     args: [--nav, val_unseen, --nav-scale, "0.05", --trials, "12", --oracle-stop],
     episodes: 12, successes: 4, slack: 1, slow: true}
  - {models: bc_arm7, embodiment: arm7, args: [--suite, spatial, --trials, "1"],
     episodes: 10, successes: 8, slack: 1, slow: true}
  - {models: default, embodiment: arm7, args: [--suite, spatial, --trials, "10"],
     episodes: 100, successes: 74, slack: 5, slow: true}
  - {models: default, embodiment: arm6, args: [--suite, goal, --trials, "10"],
     episodes: 100, successes: 32, slack: 5, slow: true}
  - {models: bc_arm7, embodiment: arm7, args: [--suite, spatial, --trials, "10"],
     episodes: 100, successes: 79, slack: 5, slow: true}
