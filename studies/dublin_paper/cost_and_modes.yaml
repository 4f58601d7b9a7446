# The study's MILP experiments on cost and modes (paper Figs. "Objective cost" and the two
# "multi-modal combinations" figures): the 500 O-D pairs of Dublin City Centre, 10-300 hubs,
# every mode at every hub (as the study assigns them), default preferences and no e-car.
# "Original graph" is the optimum on the full network: `exact` (equal to the MILP on every
# checked instance); "reduced graph" is the study's k + 2 reduction solved as a MILP.
name: cost_and_modes
kind: static
base:
  net: ../../sumo_scenarios/dublin_cc/dcc.net.xml.gz
  od: ../../sumo_scenarios/dublin_cc/od_pairs.csv
factors:
  layout: ../../hub_layouts/dublin_bikes_*.yaml
  modes: [all]
  ban: [[], [ecar]]
  algorithm: [exact, milp-reduced]
seeds: 1
baseline: {layout: dublin_bikes_100, ban: "none", algorithm: exact}
plots:
  - {x: layout, y: cost_mean}
  - {x: layout, y: share_walk_only}
  - {x: layout, y: miss_rate}
output: ../../out/studies/cost_and_modes
