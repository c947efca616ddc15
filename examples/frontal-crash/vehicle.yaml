# The body structure of a mid-size passenger car (issue 12 §1), shared by the load cases
# full-frontal.yaml, offset-40.yaml and angled-30.yaml (each includes this file and adds its
# barrier, initial velocity, control and output). Axes: x rearward, y left, z up, the ground at
# z = 0; the bumper's front face at x = 10. README.md describes the structure, its sections and
# its masses.
materials:
  # HSLA 340 (rails, crash boxes, subframe, sills): hardening to 560 MPa at 50 % strain.
  hsla:
    E: 210 GPa
    density: 7850 kg/m^3
    yield: 340 MPa
    curve: [[0, 340 MPa], [0.02, 385 MPa], [0.05, 420 MPa], [0.1, 455 MPa], [0.2, 500 MPa], [0.3, 525 MPa], [0.5, 560 MPa]]
  # DC04 mild steel (cross members, tunnel, radiator support).
  mild:
    E: 210 GPa
    density: 7850 kg/m^3
    yield: 180 MPa
    curve: [[0, 180 MPa], [0.02, 215 MPa], [0.05, 245 MPa], [0.1, 275 MPa], [0.2, 310 MPa], [0.3, 335 MPa], [0.5, 365 MPa]]
  # Press-hardened boron steel 22MnB5 (bumper beam, A- and B-pillars).
  boron:
    E: 210 GPa
    density: 7850 kg/m^3
    yield: 1050 MPa
    curve: [[0, 1050 MPa], [0.01, 1250 MPa], [0.02, 1350 MPa], [0.05, 1450 MPa], [0.1, 1500 MPa], [0.5, 1550 MPa]]
sections:
  # Members along y with orientation z: width along x, height along z.
  bumper: {shape: rectangle, width: 60 mm, height: 110 mm, thickness: 1.8 mm, material: boron}
  crash_box: {shape: rectangle, width: 100 mm, height: 80 mm, thickness: 1.8 mm, material: hsla}
  # Front rail: a hat (open side inboard) closed by a plate, spot-welded at 25 mm.
  rail: {shape: hat, width: 90 mm, height: 110 mm, flange: 20 mm, thickness: 2.5 mm, plate_thickness: 2.0 mm, spotweld_pitch: 25 mm, material: hsla}
  # The kick-down is reinforced so that the rail folds ahead of it.
  rail_kick: {shape: hat, width: 90 mm, height: 110 mm, flange: 20 mm, thickness: 3.0 mm, plate_thickness: 2.5 mm, spotweld_pitch: 25 mm, material: hsla}
  floor_rail: {shape: hat, width: 80 mm, height: 60 mm, flange: 20 mm, thickness: 1.8 mm, plate_thickness: 0.8 mm, spotweld_pitch: 20 mm, material: hsla}
  apron: {shape: rectangle, width: 70 mm, height: 70 mm, thickness: 1.2 mm, material: hsla}
  radiator_support: {shape: rectangle, width: 50 mm, height: 50 mm, thickness: 1.2 mm, material: mild}
  subframe: {shape: rectangle, width: 70 mm, height: 60 mm, thickness: 1.4 mm, material: hsla}
  sill: {shape: double_hat, width: 100 mm, height: 150 mm, flange: 20 mm, thickness: 2.0 mm, spotweld_pitch: 40 mm, material: hsla}
  hinge_pillar: {shape: rectangle, width: 120 mm, height: 100 mm, thickness: 2.0 mm, material: hsla}
  a_pillar: {shape: rectangle, width: 70 mm, height: 60 mm, thickness: 1.8 mm, material: boron}
  b_pillar: {shape: hat, width: 120 mm, height: 60 mm, flange: 20 mm, thickness: 1.8 mm, plate_thickness: 1.0 mm, spotweld_pitch: 20 mm, material: boron}
  roof_rail: {shape: rectangle, width: 60 mm, height: 50 mm, thickness: 1.5 mm, material: hsla}
  cross_member: {shape: rectangle, width: 80 mm, height: 60 mm, thickness: 1.5 mm, material: mild}
  # The dash cross member stands for the dash panel, the cowl and the lower dash cross member
  # that stop the engine: a closed box 120 x 150 mm of 2.5 mm boron steel.
  dash_cross: {shape: rectangle, width: 120 mm, height: 150 mm, thickness: 2.5 mm, material: boron}
  tunnel: {shape: hat, width: 160 mm, height: 120 mm, flange: 20 mm, thickness: 1.5 mm, plate_thickness: 0.8 mm, spotweld_pitch: 20 mm, material: mild}
  rear_rail: {shape: hat, width: 80 mm, height: 100 mm, flange: 20 mm, thickness: 1.6 mm, plate_thickness: 1.0 mm, spotweld_pitch: 25 mm, material: hsla}
  c_pillar: {shape: rectangle, width: 80 mm, height: 60 mm, thickness: 1.5 mm, material: hsla}
nodes:
  # bumper beam, centre line x = 40 (front face 10 mm behind the wall), 450 mm above the ground
  1: [40, -620, 450]
  2: [40, -450, 450]
  3: [40, 450, 450]
  4: [40, 620, 450]
  # crash boxes from the bumper's rear face (x = 70) to the rails (x = 250); 5 and 7 go onto
  # the bumper nodes with the joints
  5: [70, -450, 450]
  6: [250, -450, 450]
  7: [70, 450, 450]
  8: [250, 450, 450]
  # front rails (right: y < 0): engine-bay part, kick-down start (front wheel), dash, heel kick
  9: [450, -450, 450]
  10: [650, -450, 450]
  11: [850, -450, 450]
  12: [1150, -450, 220]
  13: [2300, -450, 240]
  14: [3000, -500, 320]
  15: [450, 450, 450]
  16: [650, 450, 450]
  17: [850, 450, 450]
  18: [1150, 450, 220]
  19: [2300, 450, 240]
  20: [3000, 500, 320]
  # upper load path: radiator support top corners, A-pillar bases
  21: [300, -680, 650]
  22: [1050, -700, 850]
  23: [300, 680, 650]
  24: [1050, 700, 850]
  # subframe front corners (its rear ends are on the rails at the dash, 12 and 18)
  25: [250, -420, 250]
  26: [250, 420, 250]
  # engine and gearbox mounts (nodes of the rigid body `powertrain`)
  27: [650, -330, 500]
  28: [650, 330, 500]
  # hinge pillars: sill front, dash cross member
  31: [1050, -730, 300]
  32: [1050, -720, 550]
  33: [1050, 730, 300]
  34: [1050, 720, 550]
  # roof: windshield header, B-pillar tops, rear header
  35: [1750, -620, 1250]
  36: [1750, 620, 1250]
  37: [2300, -640, 1280]
  38: [2950, -620, 1220]
  39: [2300, 640, 1280]
  40: [2950, 620, 1220]
  # sills: B-pillar bases, rear ends; the B-pillars start on the sills' top faces (z = 375)
  41: [2300, -740, 300]
  42: [3000, -740, 300]
  43: [2300, 740, 300]
  44: [3000, 740, 300]
  45: [2300, -740, 375]
  46: [2300, 740, 375]
  # rear rails: rear wheel (C-pillar foot), rear end
  47: [3400, -520, 350]
  48: [4700, -500, 450]
  49: [3400, 520, 350]
  50: [4700, 500, 450]
  # tunnel: toe board, seat cross member, heel kick
  51: [1150, 0, 450]
  52: [2300, 0, 350]
  53: [3000, 0, 320]
  # front wheel centres (rigid bodies wheel_right / wheel_left): 610 mm wheels, 390 mm ahead of
  # the hinge pillars' centre lines
  54: [640, -760, 300]
  55: [640, 760, 300]
members:
  # front end
  - {id: 1, nodes: [1, 2], type: superbeam, section: bumper, orientation: [0, 0, 1]}
  - {id: 2, nodes: [2, 3], type: superbeam, section: bumper, orientation: [0, 0, 1], elements: 3}
  - {id: 3, nodes: [3, 4], type: superbeam, section: bumper, orientation: [0, 0, 1]}
  - {id: 4, nodes: [5, 6], type: superbeam, section: crash_box, orientation: [0, 0, 1], trigger: start}
  - {id: 5, nodes: [7, 8], type: superbeam, section: crash_box, orientation: [0, 0, 1], trigger: start}
  - {id: 6, nodes: [6, 9], type: superbeam, section: rail, orientation: [0, 0, 1]}
  - {id: 7, nodes: [9, 10], type: superbeam, section: rail, orientation: [0, 0, 1]}
  - {id: 8, nodes: [10, 11], type: superbeam, section: rail, orientation: [0, 0, 1]}
  - {id: 9, nodes: [11, 12], type: superbeam, section: rail_kick, orientation: [0, 0, 1]}
  - {id: 10, nodes: [8, 15], type: superbeam, section: rail, orientation: [0, 0, 1]}
  - {id: 11, nodes: [15, 16], type: superbeam, section: rail, orientation: [0, 0, 1]}
  - {id: 12, nodes: [16, 17], type: superbeam, section: rail, orientation: [0, 0, 1]}
  - {id: 13, nodes: [17, 18], type: superbeam, section: rail_kick, orientation: [0, 0, 1]}
  - {id: 14, nodes: [6, 21], type: superbeam, section: radiator_support, orientation: [1, 0, 0]}
  - {id: 15, nodes: [8, 23], type: superbeam, section: radiator_support, orientation: [1, 0, 0]}
  - {id: 16, nodes: [21, 23], type: superbeam, section: radiator_support, orientation: [0, 0, 1], elements: 2}
  - {id: 17, nodes: [21, 22], type: superbeam, section: apron, orientation: [0, 0, 1], elements: 2}
  - {id: 18, nodes: [23, 24], type: superbeam, section: apron, orientation: [0, 0, 1], elements: 2}
  - {id: 19, nodes: [6, 25], type: superbeam, section: subframe, orientation: [1, 0, 0]}
  - {id: 20, nodes: [8, 26], type: superbeam, section: subframe, orientation: [1, 0, 0]}
  - {id: 21, nodes: [25, 26], type: superbeam, section: subframe, orientation: [0, 0, 1], elements: 2}
  - {id: 22, nodes: [25, 12], type: superbeam, section: subframe, orientation: [0, 0, 1], elements: 2}
  - {id: 23, nodes: [26, 18], type: superbeam, section: subframe, orientation: [0, 0, 1], elements: 2}
  # occupant cell
  - {id: 30, nodes: [31, 32], type: superbeam, section: hinge_pillar, orientation: [1, 0, 0]}
  - {id: 31, nodes: [32, 22], type: superbeam, section: hinge_pillar, orientation: [1, 0, 0]}
  - {id: 32, nodes: [33, 34], type: superbeam, section: hinge_pillar, orientation: [1, 0, 0]}
  - {id: 33, nodes: [34, 24], type: superbeam, section: hinge_pillar, orientation: [1, 0, 0]}
  - {id: 34, nodes: [32, 34], type: superbeam, section: dash_cross, orientation: [0, 0, 1], elements: 2}
  - {id: 35, nodes: [12, 31], type: superbeam, section: rail_kick, orientation: [0, 0, 1]}
  - {id: 36, nodes: [18, 33], type: superbeam, section: rail_kick, orientation: [0, 0, 1]}
  - {id: 37, nodes: [22, 35], type: superbeam, section: a_pillar, orientation: [0, 0, 1]}
  - {id: 38, nodes: [24, 36], type: superbeam, section: a_pillar, orientation: [0, 0, 1]}
  - {id: 39, nodes: [35, 36], type: superbeam, section: roof_rail, orientation: [1, 0, 0], elements: 2}
  - {id: 40, nodes: [35, 37], type: superbeam, section: roof_rail, orientation: [0, 0, 1]}
  - {id: 41, nodes: [37, 38], type: superbeam, section: roof_rail, orientation: [0, 0, 1]}
  - {id: 42, nodes: [36, 39], type: superbeam, section: roof_rail, orientation: [0, 0, 1]}
  - {id: 43, nodes: [39, 40], type: superbeam, section: roof_rail, orientation: [0, 0, 1]}
  - {id: 44, nodes: [37, 39], type: superbeam, section: roof_rail, orientation: [1, 0, 0], elements: 2}
  - {id: 45, nodes: [38, 40], type: superbeam, section: roof_rail, orientation: [1, 0, 0], elements: 2}
  - {id: 46, nodes: [45, 37], type: superbeam, section: b_pillar, orientation: [1, 0, 0], elements: 2}
  - {id: 47, nodes: [46, 39], type: superbeam, section: b_pillar, orientation: [1, 0, 0], elements: 2}
  - {id: 48, nodes: [31, 41], type: superbeam, section: sill, orientation: [0, 0, 1], elements: 2}
  - {id: 49, nodes: [41, 42], type: superbeam, section: sill, orientation: [0, 0, 1]}
  - {id: 50, nodes: [33, 43], type: superbeam, section: sill, orientation: [0, 0, 1], elements: 2}
  - {id: 51, nodes: [43, 44], type: superbeam, section: sill, orientation: [0, 0, 1]}
  - {id: 52, nodes: [38, 47], type: superbeam, section: c_pillar, orientation: [1, 0, 0]}
  - {id: 53, nodes: [40, 49], type: superbeam, section: c_pillar, orientation: [1, 0, 0]}
  # floor: floor rails, cross members, tunnel
  - {id: 60, nodes: [12, 13], type: superbeam, section: floor_rail, orientation: [0, 0, 1], elements: 2}
  - {id: 61, nodes: [13, 14], type: superbeam, section: floor_rail, orientation: [0, 0, 1]}
  - {id: 62, nodes: [18, 19], type: superbeam, section: floor_rail, orientation: [0, 0, 1], elements: 2}
  - {id: 63, nodes: [19, 20], type: superbeam, section: floor_rail, orientation: [0, 0, 1]}
  - {id: 64, nodes: [12, 51], type: superbeam, section: cross_member, orientation: [0, 0, 1]}
  - {id: 65, nodes: [51, 18], type: superbeam, section: cross_member, orientation: [0, 0, 1]}
  - {id: 66, nodes: [41, 13], type: superbeam, section: cross_member, orientation: [0, 0, 1]}
  - {id: 67, nodes: [13, 52], type: superbeam, section: cross_member, orientation: [0, 0, 1]}
  - {id: 68, nodes: [52, 19], type: superbeam, section: cross_member, orientation: [0, 0, 1]}
  - {id: 69, nodes: [19, 43], type: superbeam, section: cross_member, orientation: [0, 0, 1]}
  - {id: 70, nodes: [42, 14], type: superbeam, section: cross_member, orientation: [0, 0, 1]}
  - {id: 71, nodes: [14, 53], type: superbeam, section: cross_member, orientation: [0, 0, 1]}
  - {id: 72, nodes: [53, 20], type: superbeam, section: cross_member, orientation: [0, 0, 1]}
  - {id: 73, nodes: [20, 44], type: superbeam, section: cross_member, orientation: [0, 0, 1]}
  - {id: 74, nodes: [51, 52], type: superbeam, section: tunnel, orientation: [0, 0, 1], elements: 2}
  - {id: 75, nodes: [52, 53], type: superbeam, section: tunnel, orientation: [0, 0, 1]}
  # rear: rear rails from the heel kick over the rear wheels, rear cross member
  - {id: 80, nodes: [14, 47], type: superbeam, section: rear_rail, orientation: [0, 0, 1]}
  - {id: 81, nodes: [47, 48], type: superbeam, section: rear_rail, orientation: [0, 0, 1], elements: 2}
  - {id: 82, nodes: [20, 49], type: superbeam, section: rear_rail, orientation: [0, 0, 1]}
  - {id: 83, nodes: [49, 50], type: superbeam, section: rear_rail, orientation: [0, 0, 1], elements: 2}
  - {id: 84, nodes: [48, 50], type: superbeam, section: cross_member, orientation: [0, 0, 1], elements: 2}
elements:
  # engine mounts: rubber, then the brackets yield at 8 kN (force against elongation, mirrored)
  - {id: 101, type: spring, nodes: [10, 27], direction: [1, 0, 0], curve: [[0, 0], [4 mm, 4 kN], [40 mm, 8 kN]]}
  - {id: 102, type: spring, nodes: [10, 27], direction: [0, 1, 0], curve: [[0, 0], [4 mm, 4 kN], [40 mm, 8 kN]]}
  - {id: 103, type: spring, nodes: [10, 27], direction: [0, 0, 1], curve: [[0, 0], [4 mm, 4 kN], [40 mm, 8 kN]]}
  - {id: 104, type: spring, nodes: [16, 28], direction: [1, 0, 0], curve: [[0, 0], [4 mm, 4 kN], [40 mm, 8 kN]]}
  - {id: 105, type: spring, nodes: [16, 28], direction: [0, 1, 0], curve: [[0, 0], [4 mm, 4 kN], [40 mm, 8 kN]]}
  - {id: 106, type: spring, nodes: [16, 28], direction: [0, 0, 1], curve: [[0, 0], [4 mm, 4 kN], [40 mm, 8 kN]]}
  # the front wheels' suspension: lower control arm and strut to the rail at the kick-down; the
  # arm's ball joint and bushings give way at about 15 kN (force against elongation, mirrored)
  - {id: 107, type: spring, nodes: [11, 54], direction: [1, 0, 0], curve: [[0, 0], [5 mm, 10 kN], [300 mm, 15 kN]]}
  - {id: 108, type: spring, nodes: [11, 54], direction: [0, 1, 0], curve: [[0, 0], [5 mm, 10 kN], [300 mm, 15 kN]]}
  - {id: 109, type: spring, nodes: [11, 54], direction: [0, 0, 1], curve: [[0, 0], [5 mm, 10 kN], [300 mm, 15 kN]]}
  - {id: 110, type: spring, nodes: [17, 55], direction: [1, 0, 0], curve: [[0, 0], [5 mm, 10 kN], [300 mm, 15 kN]]}
  - {id: 111, type: spring, nodes: [17, 55], direction: [0, 1, 0], curve: [[0, 0], [5 mm, 10 kN], [300 mm, 15 kN]]}
  - {id: 112, type: spring, nodes: [17, 55], direction: [0, 0, 1], curve: [[0, 0], [5 mm, 10 kN], [300 mm, 15 kN]]}
  # the knuckle's steering (tie rod) and camber (strut) about z and x: 2 kN m at 0.02 rad, then
  # the tie rod and the strut mount give way (moment in kN mm against rad, mirrored)
  - {id: 113, type: spring, nodes: [11, 54], rotational: true, direction: [0, 0, 1], curve: [[0, 0], [0.02, 2000], [1, 3000]]}
  - {id: 114, type: spring, nodes: [11, 54], rotational: true, direction: [1, 0, 0], curve: [[0, 0], [0.02, 2000], [1, 3000]]}
  - {id: 115, type: spring, nodes: [17, 55], rotational: true, direction: [0, 0, 1], curve: [[0, 0], [0.02, 2000], [1, 3000]]}
  - {id: 116, type: spring, nodes: [17, 55], rotational: true, direction: [1, 0, 0], curve: [[0, 0], [0.02, 2000], [1, 3000]]}
  # the rest of the car as masses where they are (README: mass breakdown)
  - {id: 201, type: mass, node: 21, mass: 15 kg}     # radiator, cooling module, headlamp R
  - {id: 202, type: mass, node: 23, mass: 15 kg}     # battery side, headlamp L
  - {id: 203, type: mass, node: 2, mass: 8 kg}       # front fascia, bumper cover R
  - {id: 204, type: mass, node: 3, mass: 8 kg}       # front fascia, bumper cover L
  - {id: 205, type: mass, node: 11, mass: 20 kg}     # strut, control arm, drive shaft R
  - {id: 206, type: mass, node: 17, mass: 20 kg}     # strut, control arm, drive shaft L
  - {id: 207, type: mass, node: 22, mass: 25 kg}     # fender, hood half, strut tower R
  - {id: 208, type: mass, node: 24, mass: 25 kg}     # fender, hood half, strut tower L
  - {id: 209, type: mass, node: 32, mass: 30 kg}     # dash panel, instrument panel, steering R
  - {id: 210, type: mass, node: 34, mass: 30 kg}     # dash panel, instrument panel, HVAC L
  - {id: 211, type: mass, node: 31, mass: 30 kg}     # front door R (hinges)
  - {id: 212, type: mass, node: 33, mass: 30 kg}     # front door L
  - {id: 213, type: mass, node: 41, mass: 40 kg}     # rear door R, floor pan, carpet R
  - {id: 214, type: mass, node: 43, mass: 40 kg}     # rear door L, floor pan, carpet L
  - {id: 215, type: mass, node: 13, mass: 100 kg}    # driver (78 kg dummy) and seat R
  - {id: 216, type: mass, node: 19, mass: 100 kg}    # passenger (78 kg dummy) and seat L
  - {id: 217, type: mass, node: 35, mass: 20 kg}     # windshield, roof panel front
  - {id: 218, type: mass, node: 36, mass: 20 kg}
  - {id: 219, type: mass, node: 37, mass: 20 kg}     # roof panel, side glass
  - {id: 220, type: mass, node: 39, mass: 20 kg}
  - {id: 221, type: mass, node: 38, mass: 15 kg}     # rear window, parcel shelf
  - {id: 222, type: mass, node: 40, mass: 15 kg}
  - {id: 223, type: mass, node: 52, mass: 40 kg}     # tunnel console, exhaust, front floor
  - {id: 224, type: mass, node: 51, mass: 25 kg}     # toe board, pedals, exhaust front
  - {id: 225, type: mass, node: 14, mass: 30 kg}     # rear seat R, heel kick
  - {id: 226, type: mass, node: 20, mass: 30 kg}     # rear seat L
  - {id: 227, type: mass, node: 53, mass: 50 kg}     # fuel tank and fuel, rear floor
  - {id: 228, type: mass, node: 47, mass: 45 kg}     # rear wheel, brake, suspension R
  - {id: 229, type: mass, node: 49, mass: 45 kg}     # rear wheel, brake, suspension L
  - {id: 230, type: mass, node: 42, mass: 20 kg}     # quarter panel, rear wheel house R
  - {id: 231, type: mass, node: 44, mass: 20 kg}
  - {id: 232, type: mass, node: 48, mass: 30 kg}     # trunk lid, rear bumper, spare wheel R
  - {id: 233, type: mass, node: 50, mass: 30 kg}     # trunk floor, rear lamps L
  - {id: 234, type: mass, node: 12, mass: 20 kg}     # front floor, wiring R
  - {id: 235, type: mass, node: 18, mass: 20 kg}     # front floor, wiring L
joints:
  # The crash boxes start at the bumper's rear face: their front ends ride on the bumper node
  # 30 mm ahead of them.
  - {name: bumper_box_right, core: 2, legs: [1, 2, 4], model: rigid}
  - {name: bumper_box_left, core: 3, legs: [2, 3, 5], model: rigid}
  # The B-pillars stand on the sills' top faces, 75 mm above the sills' centre lines.
  - {name: b_pillar_sill_right, core: 41, legs: [48, 49, 46, 66], model: rigid}
  - {name: b_pillar_sill_left, core: 43, legs: [50, 51, 47, 69], model: rigid}
rigid_bodies:
  # Engine and gearbox: 200 kg; the skin of the ancillaries in front of the block and of the
  # gearbox behind it crushes at about 60 kN, then the block itself.
  - name: powertrain
    nodes: [27, 28]
    mass: 200 kg
    centre: [650, 0, 520]
    inertia: [12 kg*m^2, 10 kg*m^2, 10 kg*m^2]
    contact:
      box: {centre: [650, 0, 500], half_sizes: [200, 280, 200]}
      crush: [[0, 0], [10 mm, 60 kN], [60 mm, 80 kN], [90 mm, 600 kN]]
      stiffness: 100 kN/mm
  # Front wheels: tyre, rim, brake disc and hub, 25 kg each. Pushed back by the barrier they
  # load the hinge pillar and the sill: the tyre deflects to its rim (about 80 mm at up to
  # 10 kN), then the rim crushes, then the hub and brake block.
  - name: wheel_right
    nodes: [54]
    mass: 25 kg
    inertia: [0.8 kg*m^2, 1.1 kg*m^2, 0.8 kg*m^2]
    contact:
      box: {centre: [640, -760, 300], half_sizes: [300, 100, 300]}
      crush: [[0, 0], [80 mm, 10 kN], [150 mm, 50 kN], [200 mm, 300 kN]]
      stiffness: 100 kN/mm
  - name: wheel_left
    nodes: [55]
    mass: 25 kg
    inertia: [0.8 kg*m^2, 1.1 kg*m^2, 0.8 kg*m^2]
    contact:
      box: {centre: [640, 760, 300], half_sizes: [300, 100, 300]}
      crush: [[0, 0], [80 mm, 10 kN], [150 mm, 50 kN], [200 mm, 300 kN]]
      stiffness: 100 kN/mm
parts:
  bumper: [1, 2, 3]
  crash_box_right: [4]
  crash_box_left: [5]
  front_rail_right: [6, 7, 8]
  front_rail_left: [10, 11, 12]
  kick_downs: [9, 13, 35, 36]
  upper_load_path: [14, 15, 16, 17, 18]
  subframe: [19, 20, 21, 22, 23]
  cell: [30, 31, 32, 33, 34, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75]
  rear: [80, 81, 82, 83, 84]
