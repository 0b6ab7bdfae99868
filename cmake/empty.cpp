// The one source of each room's link check (cmake/Rooms.cmake): the room's objects come
// from its archive, linked whole.
