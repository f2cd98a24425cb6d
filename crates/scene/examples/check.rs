//! `cargo run -p scene --example check -- SCENE.toml [KEY=VALUE ...]`: validate a scene, print its
//! summary and the effective scene (what `bubble-cosim check` will show).

fn main() {
    let mut args = std::env::args().skip(1);
    let Some(path) = args.next() else {
        eprintln!("usage: check SCENE.toml [KEY=VALUE ...]");
        std::process::exit(2);
    };
    let overrides: Vec<String> = args.collect();
    match scene::load_with_overrides(&path, &overrides) {
        Ok(s) => {
            print!("{}", s.summary());
            println!("---");
            print!("{}", s.to_toml_string());
        }
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(e.exit_code());
        }
    }
}
