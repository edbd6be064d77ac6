# Queries only: the fixture driver fixture.query_list reads nothing else.
name: table_a
queries:
  - {id: q1, instruction: "pick up the cup that was moved first", target: cup, expect: visible}
  - {id: q2, instruction: "pick up the pear that was hidden", target: pear, expect: hidden}
