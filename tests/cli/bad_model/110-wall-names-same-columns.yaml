# Two walls whose names give the same history columns (wall_a_b_force_kN twice).
nodes: {1: [0, 0, 0], 2: [100, 0, 0]}
elements:
  - {id: 1, type: mass, node: 1, mass: 1 kg}
  - {id: 2, type: mass, node: 2, mass: 1 kg}
walls:
  - {name: a b, point: [-10, 0, 0], normal: [1, 0, 0]}
  - {name: a_b, point: [-20, 0, 0], normal: [1, 0, 0]}
control: {end_time: 1 ms}
