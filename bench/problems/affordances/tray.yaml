kind: environment
name: tray
urdf: ../models/tray.urdf
contacts:
  - name: floor
    link: tray
    polygon:
      - [-0.045, -0.045, 0.01]
      - [0.045, -0.045, 0.01]
      - [0.045, 0.045, 0.01]
      - [-0.045, 0.045, 0.01]
