# A hardening exponent without the ultimate strength the Hollomon law is fitted to: ignored.
section:
  shape: rectangle
  width: 54 mm
  height: 54 mm
  thickness: 1.4 mm
material:
  E: 210 GPa
  density: 7850 kg/m^3
  yield: 250 MPa
  hardening_exponent: 0.2
