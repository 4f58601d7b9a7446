# The default closed-loop run: one morning-peak hour in Dublin City Centre, 2,100 travellers an
# hour on average over the study's 500 O-D pairs, the 100 Dublin Bikes hubs, background traffic.
# Travellers spawn during the first hour; the run goes on (at most to 90 min) until the last
# one has arrived, so that late trips are not cut off.
sumo:
  config: dcc.sumocfg
  end_s: 5400
hubs: ../../hub_layouts/dublin_bikes_100.yaml
demand:
  od: od_pairs.csv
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
  speed_interval_s: 120    # every read re-grows the ride trees; 2 min follows the traffic
policies:
  reservation: {ebike: none, escooter: none, ecar: hold}
  charge_interval_s: 300    # 100 W adds about 1 % of an e-bike battery in 5 min
  series_interval_s: 300
seed: 2024
output: ../../out/dublin_cc
