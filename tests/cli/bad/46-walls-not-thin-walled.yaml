# A walls box of 54 mm with 30 mm walls: not a thin-walled section (the rectangle refuses it too).
section:
  shape: walls
  walls:
    - points: [[-27, -27], [27, -27], [27, 27], [-27, 27]]
      closed: true
      thickness: 30 mm
material:
  E: 210 GPa
  density: 7850 kg/m^3
  yield: 250 MPa
