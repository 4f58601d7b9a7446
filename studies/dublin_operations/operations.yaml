# Operators in the loop at three times the default Dublin demand: no vans, vans on a threshold
# rule, vans on the min-cost transport plan, each with plans that count on the stock now or
# the stock expected at arrival; three seeds, paired against no operator at all.
name: dublin_operations
kind: closed-loop
base: scenario.yaml
factors:
  demand_scale: [3]
  strategy: [none, threshold, optimal]
  availability: [now, expected]
seeds: 3
baseline: {strategy: none, availability: now}
metrics: [travellers, completed, completion_rate, stockouts, walked_after_stockouts,
          stockouts_expected_by_plan, stockout_minutes, full_docks, realised_time_median_s,
          planned_time_median_s, van_km, vehicles_moved, replans, realised_over_planned]
plots:
  - {x: strategy, y: stockouts}
  - {x: strategy, y: walked_after_stockouts}
  - {x: strategy, y: realised_time_median_s}
output: ../../out/studies/dublin_operations
