//! Compositions of views: the cloth on the body from the front and the back, and strips of
//! several cloth states side by side.

use crate::{Camera, Image, Layer, Paint, RenderError, View};

/// The skin colour of the body.
pub const BODY: [f32; 3] = [0.80, 0.72, 0.62];

/// Front and back views of `cloth` (over the body `(positions, faces)` when given), each
/// `size` pixels high, framed on `frame`.
pub fn front_and_back(
    size: u32,
    body: Option<(&[f64], &[[usize; 3]])>,
    cloth: &Layer,
    frame: &[f64],
) -> Result<Image, RenderError> {
    let mut views = Vec::new();
    for view in [View::Front, View::Back] {
        let cam = Camera::framing(view, frame, size * 3 / 4, size);
        let mut img = Image::new(cam.width_px, cam.height_px);
        if let Some((bx, bf)) = body {
            img.draw(
                &cam,
                &Layer {
                    positions: bx,
                    faces: bf,
                    paint: Paint::Flat(BODY),
                },
            )?;
        }
        img.draw(&cam, cloth)?;
        views.push(img);
    }
    Ok(views[0].beside(&views[1]))
}

/// The cloth (`faces`) at each of `items` (positions, paint) on the body `(positions,
/// faces)`, seen by `cam`, side by side.
pub fn strip(
    cam: &Camera,
    (bx, body_faces): (&[f64], &[[usize; 3]]),
    faces: &[[usize; 3]],
    items: &[(&[f64], Paint)],
) -> Result<Image, RenderError> {
    let mut out: Option<Image> = None;
    for (x, paint) in items {
        let mut img = Image::new(cam.width_px, cam.height_px);
        let body = Layer {
            positions: bx,
            faces: body_faces,
            paint: Paint::Flat(BODY),
        };
        img.draw(cam, &body)?;
        let cloth = Layer {
            positions: x,
            faces,
            paint: *paint,
        };
        img.draw(cam, &cloth)?;
        out = Some(match out {
            None => img,
            Some(s) => s.beside(&img),
        });
    }
    out.ok_or_else(|| RenderError::Size("nothing to draw".into()))
}
