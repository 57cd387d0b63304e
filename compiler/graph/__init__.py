"""The graph stage: a `GraphSpec` (`spec`) → states, edges and transitions as data (`builder`, `modes`,
`weights`), each constraint named by a key (`data`) for the project stage to bind."""
