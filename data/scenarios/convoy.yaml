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
  motion: orbit                  # aircraft that cannot stop orbit their goals
  orbit_radius: 100              # on circles of 100 m around them
  orbit_speed: 25                # at 25 m/s relative to the centre (period 25 s)
  orbit_gain: 0.25               # tracking: 0.25 m/s per metre of lag
  slow_turn_angle: 0.2618        # 15 deg: turning round, slow down (to 15 m/s at 75 deg)
  free_orbit_radius: 50          # the relay aircraft (no centroid task) circles on 50 m
  free_orbit_speed: 18           # ... at 18 m/s relative to its centre
  transit_speed: 40              # far (> 2 radii) from its orbit, an aircraft closes at up to 40 m/s
  range_plan_fraction: 0.9       # plan with 90 % of each range, less orbit_radius
  tolerance_plan_fraction: 0.3   # and 30 % of each centroid tolerance
  reoffer_period: 5
  numeric_offer_test: true
  obstacle_plan_margin: 90       # plan around obstacles grown by 90 m
  goal_rate: 16                  # new formations: goals move at 16 m/s relative
  goal_speed_fraction: 0.3       # ... or faster, up to 30 % of max_speed (world frame)
  goal_jump_speed: 10            # a re-plan jump within a coalition is paced too
  plan_centre_speed: 16          # plan centres that move at most 16 m/s (the orbits follow)
  offer_max_starts: 16           # the offer test tries 16 starts
  offer_reach: 350               # ... and declines a monitoring formation farther than 350 m away
  monitor_offer_range: 600       # an intruder gets its monitoring task within 600 m of the convoy
  monitor_release_range: 650     # ... and loses it beyond 650 m
  relaxed_range_plan_fraction: 1 # a tick with no plan tries the full ranges (less the orbit)
  relaxed_obstacle_plan_margin: 30  # ... and obstacles grown by 30 m
vehicle_model:          # every controlled vehicle: OpenAMASE's aircraft (KinematicFlight)
  type: amase
  min_speed: 15         # m/s (AirVehicleConfiguration MinimumSpeed)
  nominal_speed: 25     # m/s (NominalSpeed, the Cruise profile)
  max_speed: 40         # m/s (MaximumSpeed)
  max_bank: 0.7853982   # rad = 45 degrees (every FlightProfile's MaxBankAngle)
  command_delay: 0.0667 # s: a tick's commands act 2 AMASE frames late (measured live, docs/amase.md)
vehicles:
  - id: v1              # the convoy
    controlled: false
    ground: true        # flown over: no separation from it
    radius: 5
    route: {speed: 12, waypoints: [[300, 1000], [1200, 1000], [1800, 1300], [2700, 1300]]}
  # The escorts start on their orbit: 100 m around the convoy, 120 degrees
  # apart, flying counter-clockwise (heading tangent to the circle).
  - {id: v2, start: [250, 1086.6], heading: -2.618, speed: 25, radius: 3}
  - {id: v3, start: [250, 913.4], heading: -0.5236, speed: 25, radius: 3}
  - {id: v4, start: [400, 1000], heading: 1.5708, speed: 25, radius: 3}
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
  - {id: v7, start: [900, 450], heading: 3.1416, speed: 25, radius: 3}   # on its relay orbit
  - {id: v8, controlled: false, ground: true, start: [1500, 300], radius: 5}   # ground station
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
  detection_range: 600   # a UAV's radar detects an intruder at 600 m
  range: 400             # and its camera keeps it in view within 400 m
  line_of_sight: true
