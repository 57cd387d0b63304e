"""The project stage: graph data → the runtime's constraint graph, each constraint key bound by one
`ProjectorFactory` (`factory`, `bind`), and the robot-wide constraints read at the start (`robot`)."""
