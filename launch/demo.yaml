# The README's main job: one policy server and four robots of different kinds running episodes
# at the same time, each its own process over DDS. diff_drive is the robot added through
# embodiments/template (docs/adding-a-robot.md).
dds: cyclonedds
on_failure: stop
processes:
  - name: server
    verb: serve
    args: [--models, models/default]
  - name: arm7
    verb: client
    args: [--embodiment, arm7, --suite, spatial, --tasks, "0,1,2", --trials, "1",
           --models, models/default, --video, runs/demo/videos]
  - name: arm6
    verb: client
    args: [--embodiment, arm6, --suite, goal, --tasks, "0,1,2", --trials, "1",
           --models, models/default, --video, runs/demo/videos]
  - name: nav
    verb: client
    args: [--embodiment, planar_nav, --nav, val_unseen, --trials, "3",
           --models, models/default, --video, runs/demo/videos]
  - name: diff_drive
    verb: client
    args: [--embodiment, diff_drive, --nav, val_unseen, --trials, "3",
           --models, models/default, --video, runs/demo/videos]
