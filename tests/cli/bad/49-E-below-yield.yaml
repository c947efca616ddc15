# E below the yield stress (0.1 GPa against 250 MPa): a yield strain above 1, no metal.
section:
  shape: rectangle
  width: 54 mm
  height: 54 mm
  thickness: 1.4 mm
material:
  E: 0.1 GPa
  density: 7850 kg/m^3
  yield: 250 MPa
