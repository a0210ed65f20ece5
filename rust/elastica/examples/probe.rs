//! Prints the residual of one family on a small (beta, y) grid around a point, with
//! `v = v_min(beta) + y^2`: `probe d theta_0 theta_l m p beta0 beta1 y1`.
use snaprs_elastica::{bracket, Ends, Family, Shape};
fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let ends = Ends::new(a[0], a[1], a[2]).unwrap();
    let family = Family::Inflectional {
        m: a[3] as u32,
        p: a[4] as u8,
    };
    let (b0, b1, y1) = (a[5], a[6], a[7]);
    for j in 0..=8 {
        let y = y1 * j as f64 / 8.0;
        let row: Vec<String> = (0..=8)
            .map(|i| {
                let b = b0 + (b1 - b0) * i as f64 / 8.0;
                let v = bracket::v_min(ends, b) + y * y;
                match Shape::at(family, ends, b, v) {
                    Ok(s) => {
                        let r = s.residual();
                        if std::env::var("PROBE_VALUES").is_ok() {
                            format!("{:+.1e},{:+.1e}", r[0], r[1])
                        } else {
                            format!(
                                "{}{}",
                                if r[0] > 0.0 { "+" } else { "-" },
                                if r[1] > 0.0 { "+" } else { "-" }
                            )
                        }
                    }
                    Err(_) => "..".into(),
                }
            })
            .collect();
        println!("y={y:.4} {}", row.join(" "));
    }
}
