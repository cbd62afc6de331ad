/**
 * Where the app shell meets the 3D views' cameras without importing three.js
 * (the shell and runtime stay in the small main chunk). A viewport registers
 * its element here; the runtime finds the viewports under a chapter, reads and
 * sets each orbitable view's camera for the `cam=` URL parameter, and is told
 * when the student has moved one (at the end of a drag or wheel, or a reset).
 */

/** A camera as a link keeps it: its position in scene units (the view's orbit target stays the view's own). */
export type CameraPosition = readonly [number, number, number];

export interface CameraHandle {
  /** Ids of the views the student can orbit, in the viewport's order. */
  readonly views: readonly string[];
  /** The view's camera position now (a RangeError for an id not in `views`). */
  position(view: string): CameraPosition;
  /**
   * Moves the view's camera (null: back to where the view starts, as its reset button does); linked views follow as
   * when dragged. Ignored for an id not in `views`, a position that is not three finite numbers, or one at the view's
   * orbit target.
   */
  setPosition(view: string, position: CameraPosition | null): void;
  /** Whether the view's camera is where the view starts (a link leaves it out); a RangeError for an id not in `views`. */
  isDefault(view: string): boolean;
  /**
   * Called after the student moved a camera: at the end of a drag or wheel that moved it (a touch the browser took
   * for scrolling moves nothing), after a view's reset button, and after setPosition(view, null). Not during a drag,
   * and not after setPosition with a position (its caller knows). Returns the unsubscribe.
   */
  onChange(listener: () => void): () => void;
}

const handles = new WeakMap<Element, CameraHandle>();

/** A viewport makes its cameras known (the element carries `data-cameras`, so that `camerasIn` finds it). */
export function registerCameras(element: HTMLElement, handle: CameraHandle): void {
  element.dataset.cameras = '';
  handles.set(element, handle);
}

/** The camera handles of every viewport under `root`, in document order. */
export function camerasIn(root: ParentNode): CameraHandle[] {
  return [...root.querySelectorAll<HTMLElement>('[data-cameras]')].flatMap((element) => {
    const handle = handles.get(element);
    return handle ? [handle] : [];
  });
}

/** Closer than this share of the camera's distance, a camera is taken to be at its home (float error from orbiting). */
const HOME_TOLERANCE = 1e-6;

type Offset = readonly [number, number, number];

const length = (v: Offset) => Math.hypot(v[0], v[1], v[2]);

/**
 * Where an orbitable view's camera starts, kept as its offset from the orbit target: the target is the chapter's,
 * and a chapter that frames its content moves it and the camera's distance (framing.ts). The student's moves (a drag,
 * the wheel, a link, a reset) leave the home where it is; the chapter's own placing of the camera becomes the home
 * while the camera is at home, and otherwise keeps the home's direction at the chapter's new distance, so that a reset
 * returns to the chapter's framing seen from where the view started. Pure arithmetic, unit-tested in Node.
 */
export class CameraHome {
  private home: [number, number, number];
  private atHome = true;

  constructor(offset: Offset) {
    this.home = [offset[0], offset[1], offset[2]];
  }

  /** The home: the camera's offset from its target. */
  get offset(): Offset {
    return this.home;
  }

  /** Whether a camera at `offset` from its target is at home. */
  isHome(offset: Offset): boolean {
    const gap = Math.hypot(offset[0] - this.home[0], offset[1] - this.home[1], offset[2] - this.home[2]);
    return gap <= HOME_TOLERANCE * Math.max(1, length(this.home));
  }

  /** The student (or a link, or a reset) put the camera at `offset`. */
  moved(offset: Offset): void {
    this.atHome = this.isHome(offset);
  }

  /** The chapter put the camera at `offset` (framing its content). */
  placed(offset: Offset): void {
    const distance = length(offset);
    if (this.atHome) this.home = [offset[0], offset[1], offset[2]];
    else if (distance > 0 && Number.isFinite(distance)) {
      const scale = distance / length(this.home);
      this.home = [this.home[0] * scale, this.home[1] * scale, this.home[2] * scale];
    }
    this.atHome = this.isHome(offset);
  }
}
