# The study's modified Dijkstra (paper Figs. "Execution time distribution for Dijkstra's
# algorithm" and the two "combination of multi-modal statistics ... max allowed transition of
# 2"): its time against the number of hubs, and its mode combinations with T_max = 2, default
# preferences and no e-car; its misses against the exact optimum on the same pairs. In both
# readings of its stop: `paper` as published (the destination reached in any mode: a ride may
# end there, its vehicle left off a hub, share_off_hub) and `paper-on-foot` (only on foot);
# share_no_path: the search found nothing and walking only was returned.
name: dijkstra
kind: static
base:
  net: ../../sumo_scenarios/dublin_cc/dcc.net.xml.gz
  od: ../../sumo_scenarios/dublin_cc/od_pairs.csv
factors:
  layout: ../../hub_layouts/dublin_bikes_*.yaml
  modes: [all]
  max_transitions: [2]
  ban: [[], [ecar]]
  algorithm: [paper, paper-on-foot]
seeds: 1
plots:
  - {x: layout, y: share_walk_only}
  - {x: layout, y: share_no_path}
  - {x: layout, y: share_off_hub}
  - {x: layout, y: miss_rate}
output: ../../out/studies/dijkstra
