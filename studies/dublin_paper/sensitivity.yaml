# Does the offered explanation of the 10-hub mode-split gap hold? The paper, 10 hubs: 55.7 %
# walk only by default, 62.2 % without e-cars; ours 45-57 %. docs/REPRODUCTION.md named the
# speeds (free flow here, SUMO snapshots there), e-cars' handling times (60 s to unlock and 60 s
# to dock) and T_max (4 here, where the paper's two-way split has no place for two-vehicle
# journeys). Each is a factor: SUMO's edge speeds of the default scenario's background
# traffic 30 min into its hour, no handling at all, e-cars handled three times as slowly as
# the default, and T_max = 2. The exact optimum on the 500 pairs.
name: sensitivity
kind: static
base:
  net: ../../sumo_scenarios/dublin_cc/dcc.net.xml.gz
  od: ../../sumo_scenarios/dublin_cc/od_pairs.csv
factors:
  layout: [../../hub_layouts/dublin_bikes_010.yaml]
  modes: [all]
  speeds: [free, {sumocfg: ../../sumo_scenarios/dublin_cc/dcc.sumocfg, at_s: 1800}]
  handling_s: [default, 0, {ecar: 180}]
  max_transitions: [2, 4]
  ban: [[], [ecar]]
  algorithm: [exact]
seeds: 1
baseline: {speeds: free, handling_s: default, max_transitions: 4, ban: none}
plots:
  - {x: handling_s, y: share_walk_only}
  - {x: speeds, y: share_walk_only}
  - {x: max_transitions, y: share_walk_only}
output: ../../out/studies/sensitivity
