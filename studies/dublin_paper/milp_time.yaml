# The study's MILP timing experiment (paper Fig. "execution times ... OG and RG, 20 and 50
# hubs", and "Mean execution times ... for varying numbers of e-hubs"): at 10-300 hubs, the
# MILP on the original graph as the study formulated it (`milp-per-edge`: one copy
# of each mode's graph, T_max as a row; every arc) with HiGHS and with COIN-OR CBC, the study's
# open solver (bundled with PuLP; at 20 and 50 hubs, as the paper's box plot); ehubsim's
# layered MILP on the same graph with every arc (prune: false, 20 and 50 hubs) and with its
# exact bound-based pruning; and the MILP on the reduced graph. A sample of
# the O-D pairs: the unpruned model (prune: false) takes tens of seconds per pair, up to the 60 s limit. T_max = 2 (walk,
# one ride, walk) keeps the unpruned model small enough to solve.
name: milp_time
kind: static
base:
  net: ../../sumo_scenarios/dublin_cc/dcc.net.xml.gz
  od: ../../sumo_scenarios/dublin_cc/od_pairs.csv
  sample: 10
cells:
  - {layout: ../../hub_layouts/dublin_bikes_010.yaml, modes: all, max_transitions: 2, algorithm: milp-per-edge, solver: highs}
  - {layout: ../../hub_layouts/dublin_bikes_010.yaml, modes: all, max_transitions: 2, algorithm: milp, solver: highs, prune: true}
  - {layout: ../../hub_layouts/dublin_bikes_010.yaml, modes: all, max_transitions: 2, algorithm: milp-reduced}
  - {layout: ../../hub_layouts/dublin_bikes_020.yaml, modes: all, max_transitions: 2, algorithm: milp-per-edge, solver: highs}
  - {layout: ../../hub_layouts/dublin_bikes_020.yaml, modes: all, max_transitions: 2, algorithm: milp-per-edge, solver: cbc}
  - {layout: ../../hub_layouts/dublin_bikes_020.yaml, modes: all, max_transitions: 2, algorithm: milp, solver: highs, prune: false}
  - {layout: ../../hub_layouts/dublin_bikes_020.yaml, modes: all, max_transitions: 2, algorithm: milp, solver: highs, prune: true}
  - {layout: ../../hub_layouts/dublin_bikes_020.yaml, modes: all, max_transitions: 2, algorithm: milp-reduced}
  - {layout: ../../hub_layouts/dublin_bikes_050.yaml, modes: all, max_transitions: 2, algorithm: milp-per-edge, solver: highs}
  - {layout: ../../hub_layouts/dublin_bikes_050.yaml, modes: all, max_transitions: 2, algorithm: milp-per-edge, solver: cbc}
  - {layout: ../../hub_layouts/dublin_bikes_050.yaml, modes: all, max_transitions: 2, algorithm: milp, solver: highs, prune: false}
  - {layout: ../../hub_layouts/dublin_bikes_050.yaml, modes: all, max_transitions: 2, algorithm: milp, solver: highs, prune: true}
  - {layout: ../../hub_layouts/dublin_bikes_050.yaml, modes: all, max_transitions: 2, algorithm: milp-reduced}
  - {layout: ../../hub_layouts/dublin_bikes_100.yaml, modes: all, max_transitions: 2, algorithm: milp-per-edge, solver: highs}
  - {layout: ../../hub_layouts/dublin_bikes_100.yaml, modes: all, max_transitions: 2, algorithm: milp, solver: highs, prune: true}
  - {layout: ../../hub_layouts/dublin_bikes_100.yaml, modes: all, max_transitions: 2, algorithm: milp-reduced}
  - {layout: ../../hub_layouts/dublin_bikes_200.yaml, modes: all, max_transitions: 2, algorithm: milp-per-edge, solver: highs}
  - {layout: ../../hub_layouts/dublin_bikes_200.yaml, modes: all, max_transitions: 2, algorithm: milp, solver: highs, prune: true}
  - {layout: ../../hub_layouts/dublin_bikes_200.yaml, modes: all, max_transitions: 2, algorithm: milp-reduced}
  - {layout: ../../hub_layouts/dublin_bikes_300.yaml, modes: all, max_transitions: 2, algorithm: milp-per-edge, solver: highs}
  - {layout: ../../hub_layouts/dublin_bikes_300.yaml, modes: all, max_transitions: 2, algorithm: milp, solver: highs, prune: true}
  - {layout: ../../hub_layouts/dublin_bikes_300.yaml, modes: all, max_transitions: 2, algorithm: milp-reduced}
seeds: 1
plots:  # the timing figures are run_all.py's (docs/reproduction/figures/)
  - {x: layout, y: time_limit_hits}
baseline: {layout: dublin_bikes_020, algorithm: milp, solver: highs, prune: true}
output: ../../out/studies/milp_time
