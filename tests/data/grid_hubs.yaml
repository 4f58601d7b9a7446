# Hubs on the 5 x 5 test grid (tests/nets/grid.net.xml).
hubs:
  - id: west
    edge: x00
    pos: 20
    modes:
      ebike: {vehicles: 3, docks: 5, soc: [0.9, 0.5, 0.08]}
      ecar: {vehicles: 1, docks: 2, soc: 0.8}
  - id: middle
    edge: x20
    pos: 100
    modes:
      ebike: {vehicles: 0, docks: 4}
      escooter: {vehicles: 2, docks: 4, soc: 0.7}
  - id: east
    lon: -6.2612
    lat: 53.3472
    modes:
      escooter: {vehicles: 0, docks: 4}
      ecar: {vehicles: 0, docks: 2}
