# The demo with the vendors mixed on the wire: the server on Fast DDS, the robots on both.
dds: cyclonedds
on_failure: stop
processes:
  - name: server
    verb: serve
    dds: fastdds
    args: [--models, models/default]
  - name: arm7
    verb: client
    dds: fastdds
    args: [--embodiment, arm7, --suite, spatial, --tasks, "0,1,2", --trials, "1",
           --models, models/default, --video, runs/demo_mixed/videos]
  - name: arm6
    verb: client
    args: [--embodiment, arm6, --suite, goal, --tasks, "0,1,2", --trials, "1",
           --models, models/default, --video, runs/demo_mixed/videos]
  - name: nav
    verb: client
    args: [--embodiment, planar_nav, --nav, val_unseen, --trials, "3",
           --models, models/default, --video, runs/demo_mixed/videos]
