# Traveller demand for a one-hour run: travellers per hour, piecewise constant, over the
# O-D pairs of od_pairs.csv (each traveller draws a pair uniformly, from the scenario's seed).
# A morning-peak shape averaging 2,000 travellers per hour.
od: od_pairs.csv
rates:
  - {begin_s: 0, end_s: 900, per_hour: 1200}
  - {begin_s: 900, end_s: 1800, per_hour: 2400}
  - {begin_s: 1800, end_s: 2700, per_hour: 3000}
  - {begin_s: 2700, end_s: 3600, per_hour: 1400}
