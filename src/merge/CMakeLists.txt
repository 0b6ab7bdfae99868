# merge: the tiles of a frame (render --tile) merged into the frame, exactly. Reads pass facts
# from the pass model and files through io; knows nothing of rendering.
pf_add_room(merge ROOMS passes io core LIBS fmt::fmt SOURCES
  tile_merge.cpp
)
