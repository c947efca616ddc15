# A 54 mm box of 25 mm walls: thin-walled by the reader's rule, but no folding pattern fits it; the
# error names the section map.
section:
  shape: rectangle
  width: 54 mm
  height: 54 mm
  thickness: 25 mm
material:
  E: 210 GPa
  density: 7850 kg/m^3
  yield: 250 MPa
