# The shelf family's cubby (models/cubby.urdf): a shelf box open at the front (its -y side) only, inside
# 0.60 m wide, 0.36 m deep and 0.60 m tall, its floor at 0.80 m; origin on the floor under the inside's
# centre. Objects on its floor are reached from the front only, past whatever stands before them.
kind: environment
name: cubby
urdf: ../models/cubby.urdf
contacts:
  # the floor's upper face, 3 cm inside the side walls and 2 cm inside the back wall, 4 cm inside the front
  # edge (centred on the origin: `at (x, y)` is the cubby's x, y); counter-clockwise seen from above: outward
  # normal +z
  - name: floor
    link: cubby
    polygon:
      - [-0.27, -0.16, 0.80]
      - [0.27, -0.16, 0.80]
      - [0.27, 0.16, 0.80]
      - [-0.27, 0.16, 0.80]
