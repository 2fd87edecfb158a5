// Display parameters of the head-mounted display (the course's View-Master style HMD), in one place.
// Lengths in millimetres, the screen resolution in pixels. Pages and tests import these; a page may
// override single values from its URL (see render page).

export const displayParameters = Object.freeze({
  screenWidthMm: 132.5,       // physical width of the phone/LCD screen shared by both eyes
  screenHeightMm: 74.5,
  screenWidthPx: 1920,
  screenHeightPx: 1080,
  lensFocalLengthMm: 40,      // focal length of each lens
  lensScreenDistanceMm: 39,   // lens to screen; just inside the focal length, so a magnified virtual image
  eyeReliefMm: 18,            // eye to lens
  ipdMm: 64,                  // interpupillary distance; the lens centres sit IPD apart on the screen
  headLengthMm: 200,          // neck model: eye centre in front of the neck pivot (−z in head coordinates)
  neckLengthMm: 200,          // neck model: eye centre above the neck pivot (+y)
  nearMm: 100,
  farMm: 100000,
  distortionK1: 0.34,         // radial lens distortion r' = r (1 + K1 r² + K2 r⁴), r normalised by
  distortionK2: 0.55,         //   the half width of one eye's half of the screen
});

/** Magnification of the lens for the screen at distance d inside the focal length f: f / (f − d). */
export function magnification(p = displayParameters) {
  return p.lensFocalLengthMm / (p.lensFocalLengthMm - p.lensScreenDistanceMm);
}

/** Distance from the eye to the virtual image of the screen: 1/(1/d − 1/f) + eye relief. */
export function virtualImageDistanceMm(p = displayParameters) {
  return 1 / (1 / p.lensScreenDistanceMm - 1 / p.lensFocalLengthMm) + p.eyeReliefMm;
}
