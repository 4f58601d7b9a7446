# A small closed loop on the 5 x 5 test grid: a stock-out at "west" for the third traveller.
sumo:
  config: grid.sumocfg
  end_s: 1800
hubs: ../data/grid_hubs.yaml
demand:
  trips: grid_trips.csv
profiles:
  - {name: neutral, share: 1.0, alpha: {walk: 2.0}}
policies:
  reservation: none
seed: 7
output: ../../out/test_grid
