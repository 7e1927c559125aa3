# A robot profile for the prompt tests: a small robot with no arm joint control, no driving
# commands and no user query, with one command and one perception call the built-in table lacks.
commands:
  - name: slam
    shape: bare
    summary: Start SLAM and localisation.
    example: "slam;"
  - name: goto
    aliases: [navigate_to]
    shape: pose
    args:
      - {name: x, type: number, unit: m, doc: "x in the map frame"}
      - {name: y, type: number, unit: m, doc: "y in the map frame"}
      - {name: yaw, type: number, unit: deg, min: -180, max: 180, doc: "final heading"}
    requires: [slam]
    summary: Navigate to a pose.
    example: "goto 2.0, 1.5, 45;"
  - name: turnleft
    shape: one
    args:
      - {name: angle, type: number, unit: deg, min: 0, minExclusive: true, max: 90}
    summary: Rotate in place counter-clockwise.
    example: "turnleft 30;"
  - name: grasp
    aliases: [pick_up]
    shape: one
    args:
      - {name: object, type: string, doc: "name of a detected object"}
    summary: Pick the object up.
    example: 'grasp "cup";'
  - name: place
    shape: one
    args:
      - {name: target, type: string}
    requires: [grasp]
    summary: Put the held object down.
    example: 'place "shelf";'
  - name: say
    shape: one
    args:
      - {name: message, type: any}
    summary: Speak to the user.
    example: 'say "hello";'
  - name: dock
    aliases: [go_charge]
    shape: bare
    requires: [slam]
    summary: Drive onto the charging dock.
    example: "dock;"
queries:
  - name: get_objects
    shape: bare
    result: list
    summary: The names of the objects detected so far.
    example: "seen = get_objects;"
  - name: read_label
    shape: call
    args:
      - {name: object, type: string, doc: "an object with a printed label"}
    result: string
    summary: The text printed on an object's label.
    example: 'text = read_label("box");'
