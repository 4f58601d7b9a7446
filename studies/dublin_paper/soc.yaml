# The study's energy experiment (paper Figs. "Average time cost for different initial battery
# levels" and "mode usage ... for e-car only"): every vehicle at one initial charge, with only
# e-cars, only e-bikes, or all modes at the hubs (100 hubs). The batteries are the measured
# ones (a 40 kWh e-car rides 250 km), so charge binds only just above the 5 % reserve: the
# levels are dense there. The paper's own figures come from its modified Dijkstra: `paper`
# (as published) beside `exact`.
name: soc
kind: static
base:
  net: ../../sumo_scenarios/dublin_cc/dcc.net.xml.gz
  od: ../../sumo_scenarios/dublin_cc/od_pairs.csv
factors:
  layout: [../../hub_layouts/dublin_bikes_100.yaml]
  modes: [[ecar], [ebike], all]
  soc: [0.051, 0.053, 0.056, 0.06, 0.07, 0.1, 0.3, 1.0]
  algorithm: [exact, paper]
seeds: 1
plots:
  - {x: soc, y: cost_mean}
  - {x: soc, y: use_ecar}
  - {x: soc, y: use_ebike}
output: ../../out/studies/soc
