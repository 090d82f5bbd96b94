name: rate_list
sumocfg: scenario.sumocfg
cavs: {mode: rate, rate: 0.25, seed: 3}
lidar: {elevation_list_deg: [2.0, 0.0, -2.0, -5.0, -10.0, -15.0]}
