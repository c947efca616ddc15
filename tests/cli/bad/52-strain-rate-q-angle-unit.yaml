# A strain-rate exponent with an angle unit: a ratio takes none.
section:
  shape: rectangle
  width: 54 mm
  height: 54 mm
  thickness: 1.4 mm
material:
  E: 210 GPa
  density: 7850 kg/m^3
  yield: 250 MPa
  strain_rate: {D: 40.4 /s, q: 5 deg}
