// The game world's size in world units (y is height, 0 the floor, 200 the ceiling) and the view's aspect limits:
// shared by render.js and sprites.js.

export const WORLD_H = 200;
export const GROUND_H = 28;
export const VIEW_H = WORLD_H + GROUND_H;
export const MIN_ASPECT = 0.5;
export const MAX_ASPECT = 1.25;
