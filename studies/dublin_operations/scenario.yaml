# Dublin City Centre, as the default scenario (sumo_scenarios/dublin_cc/scenario.yaml), with an
# operator: vans that rebalance e-bikes and e-scooters between the 100 hubs every 10 minutes.
# The study (operations.yaml) runs it at three times the default demand and varies the vans'
# strategy (none / threshold / optimal) and what plans count on (the stock now / expected).
sumo:
  config: ../../sumo_scenarios/dublin_cc/dcc.sumocfg
  end_s: 5400
hubs: ../../hub_layouts/dublin_bikes_100.yaml
demand:
  od: ../../sumo_scenarios/dublin_cc/od_pairs.csv
  rates:
    - {begin_s: 0, end_s: 900, per_hour: 1300}
    - {begin_s: 900, end_s: 1800, per_hour: 2500}
    - {begin_s: 1800, end_s: 2700, per_hour: 3100}
    - {begin_s: 2700, end_s: 3600, per_hour: 1500}
profiles:
  - {name: neutral, share: 0.6}
  - {name: active, share: 0.25, alpha: {walk: 0.9, ebike: 0.8}, ban: [ecar]}
  - {name: hurried, share: 0.15, alpha: {walk: 2.0}, max_transitions: 2}
router:
  algorithm: exact
  speed_interval_s: 120
  availability: now
policies:
  reservation: {ebike: none, escooter: none, ecar: hold}
  charge_interval_s: 300
  series_interval_s: 300
  rebalancing:
    vans: 6               # a city operator's morning shift
    capacity: 15          # a van's racks
    interval_s: 600
    strategy: optimal
    handling_s: 15        # per vehicle loaded or unloaded
    low: 0.25
    high: 0.75
    target: 0.5
seed: 2024
output: ../../out/dublin_operations/run
