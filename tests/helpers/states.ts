/**
 * The shapes of the `data-state` the keyframe chapters publish, as the tests read them (the DOM tests from the mounted
 * chapter, the browser tests from the page): one declaration for both layers.
 */

/** keyframes-2d's data-state. */
export interface Kf2dState {
  keys: number[][];
  times: number[] | null;
  t: number;
  fps: number;
  key: number;
  playing: boolean;
  segment: number;
  u: number;
  p: number[];
  theta: number;
  frame: number;
  frames: number;
  keyTimes: number[];
}

/** keyframes-3d's data-state. */
export interface Kf3dState {
  keys: number[][];
  times: number[] | null;
  interp: string;
  order: string;
  samples: number;
  t: number;
  key: number;
  playing: boolean;
  segment: number;
  u: number;
  now: number[];
  rotation: number[];
  sampleTimes: number[];
  samplePoses: number[][];
}
