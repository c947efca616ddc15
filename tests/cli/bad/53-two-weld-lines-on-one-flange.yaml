# Two weld lines on the same flange pair: which pitch holds? Refused (the last one won).
section:
  shape: walls
  walls:
    - points: [[-30, 0], [-30, 40], [30, 40], [30, 0], [50, 0]]
      thickness: 1.5 mm
    - points: [[-50, 0], [50, 0]]
      thickness: 1.5 mm
  spotwelds:
    - points: [[30, 0], [50, 0]]
      pitch: 20 mm
    - points: [[50, 0], [30, 0]]
      pitch: 40 mm
material:
  E: 210 GPa
  density: 7850 kg/m^3
  yield: 250 MPa
