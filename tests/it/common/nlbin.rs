//! A text `.nl` file rewritten in AMPL's binary format, as ASL's `fg_write`
//! writes it (segment letters and expression codes as bytes, integers as 4
//! bytes, numbers as 8, bound types as digit characters): no binary writer
//! was at hand, and the text files are.

fn int(out: &mut Vec<u8>, big: bool, s: &str) {
    let v: i32 = s.parse().expect("an integer");
    out.extend(if big {
        v.to_be_bytes()
    } else {
        v.to_le_bytes()
    });
}

fn dbl(out: &mut Vec<u8>, big: bool, s: &str) {
    let v: f64 = s.parse().expect("a number");
    out.extend(if big {
        v.to_be_bytes()
    } else {
        v.to_le_bytes()
    });
}

/// The binary form of a (well-formed) text `.nl` file.
pub fn to_binary(text: &str, big: bool) -> Vec<u8> {
    let lines: Vec<&str> = text
        .lines()
        .map(|l| l.split('#').next().unwrap_or("").trim())
        .collect();
    let mut out = Vec::new();
    let sizes: Vec<usize> = lines[1]
        .split_whitespace()
        .map(|w| w.parse().expect("a size"))
        .collect();
    let (n, m) = (sizes[0], sizes[1]);
    for (k, line) in lines[..10].iter().enumerate() {
        let line = match k {
            0 => format!("b{}", &line[1..]),
            5 => {
                let w: Vec<&str> = line.split_whitespace().collect();
                let flags = w.get(3).copied().unwrap_or("0");
                format!(" {} {} {} {flags}", w[0], w[1], if big { 2 } else { 1 })
            }
            _ => format!(" {line}"),
        };
        out.extend(line.as_bytes());
        out.push(b'\n');
    }
    let mut i = 10;
    let next = |i: &mut usize| {
        let l = lines[*i];
        *i += 1;
        l
    };
    while i < lines.len() {
        let l = next(&mut i);
        if l.is_empty() {
            continue;
        }
        let c = l.as_bytes()[0];
        let w: Vec<&str> = l[1..].split_whitespace().collect();
        out.push(c);
        match c {
            b'o' => {
                int(&mut out, big, w[0]);
                if w[0] == "54" {
                    int(&mut out, big, next(&mut i));
                }
            }
            b'n' => dbl(&mut out, big, w[0]),
            b'v' | b'C' => int(&mut out, big, w[0]),
            b'O' => w.iter().for_each(|x| int(&mut out, big, x)),
            b'V' | b'J' | b'G' | b'x' | b'd' | b'k' => {
                w.iter().for_each(|x| int(&mut out, big, x));
                let k: usize = w[if c == b'V' || c == b'J' || c == b'G' {
                    1
                } else {
                    0
                }]
                .parse()
                .expect("a count");
                for _ in 0..k {
                    let t: Vec<&str> = next(&mut i).split_whitespace().collect();
                    int(&mut out, big, t[0]);
                    if c != b'k' {
                        dbl(&mut out, big, t[1]);
                    }
                }
            }
            b'b' | b'r' => {
                for _ in 0..if c == b'b' { n } else { m } {
                    let t = next(&mut i);
                    out.push(t.as_bytes()[0]);
                    t[1..]
                        .split_whitespace()
                        .for_each(|x| dbl(&mut out, big, x));
                }
            }
            b'S' => {
                int(&mut out, big, w[0]);
                int(&mut out, big, w[1]);
                int(&mut out, big, &w[2].len().to_string());
                out.extend(w[2].as_bytes());
                let real = w[0].parse::<i32>().expect("a kind") & 4 != 0;
                for _ in 0..w[1].parse::<usize>().expect("a count") {
                    let t: Vec<&str> = next(&mut i).split_whitespace().collect();
                    int(&mut out, big, t[0]);
                    if real {
                        dbl(&mut out, big, t[1]);
                    } else {
                        int(&mut out, big, t[1]);
                    }
                }
            }
            other => panic!("segment {} not converted", other as char),
        }
    }
    out
}
