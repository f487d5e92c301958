# The paper's simulation (Fig. 4): a convoy (v1, ground vehicle, scripted)
# escorted by v2, v3, v4 (a centroid task on v1); v7 relays between the convoy
# and a ground station (v8, static); two intruders (v5, v6, scripted) appear,
# are detected and monitored by v2 and v3 while these keep the escort.
# Vehicles 1, 5, 6 and 8 are not controlled (the figure caption).
# Format: docs/simulation.md, "File format".  Lengths in metres, times in
# seconds, angles in radians (counter-clockwise from +x).
name: convoy
simulation:
  time_step: 0.5        # control tick
  substeps: 5           # integration steps per tick
  duration: 200
  area: {min: [0, 0], max: [3000, 2000]}
  snapshots: [0, 40, 90, 130, 170, 200]
controller:
  range_plan_fraction: 0.85      # plan with 85 % of each range
  tolerance_plan_fraction: 0.3   # and 30 % of each centroid tolerance
  reoffer_period: 5
  numeric_offer_test: true
  obstacle_plan_margin: 25       # plan around obstacles grown by 25 m
  goal_rate: 18                  # new formations: goals move at 18 m/s relative
vehicle_model:          # every controlled vehicle (small fixed-wing UAV)
  max_speed: 20
  min_speed: 10
  max_turn_rate: 0.5
  max_acceleration: 2
  loiter_radius: 30
  approach_gain: 0.15
vehicles:
  - id: v1              # the convoy
    controlled: false
    radius: 5
    route: {speed: 12, waypoints: [[300, 1000], [1200, 1000], [1800, 1300], [2700, 1300]]}
  - {id: v2, start: [260, 1060], heading: 0, speed: 12, radius: 3}
  - {id: v3, start: [260, 940], heading: 0, speed: 12, radius: 3}
  - {id: v4, start: [380, 1000], heading: 0, speed: 12, radius: 3}
  - id: v5              # intruder from the north
    controlled: false
    radius: 3
    appear: 40
    vanish: true
    route: {speed: 15, waypoints: [[700, 2100], [1300, 1600], [2000, 1650], [2600, 2150]]}
  - id: v6              # intruder from the south
    controlled: false
    radius: 3
    appear: 50
    vanish: true
    route: {speed: 15, waypoints: [[1500, -100], [1850, 750], [2450, 800], [3100, 450]]}
  - {id: v7, start: [1300, 450], heading: 1.57, speed: 10, radius: 3}
  - {id: v8, controlled: false, start: [1500, 300], radius: 5}   # ground station
obstacles:
  - id: ridge           # terrain between the station and the road
    polygon: [[820, 600], [1000, 610], [1010, 690], [830, 680]]
  - id: town            # buildings south of the road
    polygon: [[2000, 900], [2300, 900], [2300, 1050], [2000, 1050]]
  - id: hill            # north of the road
    polygon: [[800, 1350], [1050, 1300], [1000, 1500]]
tasks:
  - {id: escort, type: centroid, size: 3, at: v1, tolerance: 50}
  - {id: relay, type: relay, between: [v1, v8], range: 1000, line_of_sight: true}
monitoring:
  targets: [v5, v6]
  detection_range: 900
  range: 250
  line_of_sight: true
