//! Evaluates one function per input line `func x k` (func in F E K Ec sn cn dn am eps)
//! and prints the value with 17 significant digits: a debugging aid for comparing with
//! an outside reference, e.g. `echo "sn 1e4 0.999999" | cargo run --example eval`.
use snaprs_elliptic as el;
use std::io::BufRead;

fn main() {
    for line in std::io::stdin().lock().lines() {
        let Ok(line) = line else { break };
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() != 3 {
            continue;
        }
        let (Ok(x), Ok(k)) = (f[1].parse::<f64>(), f[2].parse::<f64>()) else {
            continue;
        };
        let v = match f[0] {
            "F" => el::ellipf(x, k),
            "E" => el::ellipeinc(x, k),
            "K" => el::ellipk(k),
            "Ec" => el::ellipe(k),
            "sn" => el::ellipj(x, k).map(|j| j.sn),
            "cn" => el::ellipj(x, k).map(|j| j.cn),
            "dn" => el::ellipj(x, k).map(|j| j.dn),
            "am" => el::ellipj(x, k).map(|j| j.am),
            "eps" => el::jacobi_epsilon(x, k),
            _ => continue,
        };
        match v {
            Ok(v) => println!("{v:e}"),
            Err(e) => println!("error: {e}"),
        }
    }
}
