# A hardening curve with the Hollomon law's ultimate and exponent: the curve won, silently.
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
  ultimate: 400 MPa
  curve: [[0, 250 MPa], [0.1, 320.7 MPa]]
