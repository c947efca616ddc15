nodes: {1: [-40, 20, 0]}
elements: [{type: mass, node: 1, mass: 1 kg}]
walls: [{name: block, point: [0, 0, 0], normal: [1, 0, 0], size: [200 mm, 100 mm], solid: true}]
control: {end_time: 1 ms}
