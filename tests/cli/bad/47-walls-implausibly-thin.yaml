# A walls box of 0.0001 mm sheet: no sheet metal (the rectangle refuses it too).
section:
  shape: walls
  walls:
    - points: [[-27, -27], [27, -27], [27, 27], [-27, 27]]
      closed: true
      thickness: 0.0001 mm
material:
  E: 210 GPa
  density: 7850 kg/m^3
  yield: 250 MPa
