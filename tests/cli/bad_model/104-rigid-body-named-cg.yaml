nodes: {1: [0, 0, 0], 2: [100, 0, 0]}
rigid_bodies: [{name: cg, nodes: [1, 2], mass: 10 kg, inertia: [1000, 1000, 1000]}]
initial_velocity: [{nodes: [1, 2], velocity: [-1 m/s, 0, 0]}]
walls: [{point: [-10, 0, 0], normal: [1, 0, 0]}]
control: {end_time: 1 ms}
