# The table of specs/models/table.urdf: a 0.8 x 1.2 m top at 0.75 m; origin on the floor under the top's centre.
kind: environment
name: table
urdf: ../../../specs/models/table.urdf
contacts:
  # the top face, 2 cm inside its edges; counter-clockwise seen from above: outward normal +z
  - name: top
    link: table
    polygon:
      - [-0.38, -0.58, 0.75]
      - [0.38, -0.58, 0.75]
      - [0.38, 0.58, 0.75]
      - [-0.38, 0.58, 0.75]
