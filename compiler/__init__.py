"""The compiler, as its stages: `parse` (.task text → syntax tree with spans), `resolve` (names checked
against the affordance files and the models → ResolvedTask), `configure` (start and goal configurations,
the runtime Scene), `graph` (states and transitions as data, constraints named by key), `project` (keys →
runtime constraints, the runtime's constraint graph). `affordances` loads and validates affordance files;
`language` declares what the language names; `compile.compile_task` is the front door."""
