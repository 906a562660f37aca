// The errors of the JavaScript package, named as the Python exceptions are.

/** The base class of every massprop error. */
export class MassPropError extends Error {
  constructor(message) {
    super(message);
    this.name = "MassPropError";
  }
}

/** A mesh that does not bound a solid, or whose arrays are wrong. */
export class MeshError extends MassPropError {
  constructor(message) {
    super(message);
    this.name = "MeshError";
  }
}

/** A file that cannot be parsed. */
export class MeshFormatError extends MassPropError {
  constructor(message) {
    super(message);
    this.name = "MeshFormatError";
  }
}

export const KINDS = { MassPropError, MeshError, MeshFormatError };
