# Video reasoning alone, on a plain video (`bcse reason VIDEO "INSTRUCTION"`):
# Record, Select, Locate, then Point in the located crop, in an expanded crop,
# and in the full image, as the paper grounds its target. No depth, no robot:
# the pixel is the answer. The reasoner writes a contact sheet of the frames it
# sent and each Point image with its box and point.
bcse: 1
name: reason
description: Record, Select, Locate and Point (crop, expanded crop, full image) on a plain video.
stages:
  robot:
    plugin: robot_driver.video
  reasoner:
    plugin: reasoner.openai
    params: {write_images: true, cache: use, cache_dir: runs/openai-cache}
  expand:
    plugin: video.expand_box
    params: {factor: 2.0}
program:
  - call: robot.history                 # video, initial (the last frame)
  - call: reasoner.record               # events
  - call: reasoner.select               # target, cue
  - call: reasoner.locate               # box, found
    in: {frame: initial}
  - call: reasoner.point                # pixel, visible: in the crop first ...
    in: {frame: initial, box: box}
  - if: not visible
    then:
      - if: found
        then:
          - call: expand.expand         # ... then in an expanded crop ...
            in: {box: box, frame: initial}
          - call: reasoner.point
            in: {frame: initial, box: expanded}
          - if: not visible             # ... then in the full image
            then:
              - call: reasoner.point
                in: {frame: initial}
result:
  success: visible
  record: [events, target, cue, found, box, visible, pixel]
