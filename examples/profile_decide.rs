fn main() {
    let text = std::fs::read_to_string("rules/bbfm.bbfm").unwrap();
    let (_, tables) = bbfm::frontend::build(&bbfm::source::SourceFile::new("r", text))
        .ok()
        .unwrap();
    let mut e = bbfm::engine::Engine::new(tables);
    let mut noise = bbfm::rng::Noise::new(1);
    let s: Vec<[f64; 6]> = (0..256)
        .map(|_| {
            [
                4.0 * noise.uniform(),
                4.0 * noise.uniform(),
                4.0 * noise.uniform(),
                6.0 * noise.uniform() - 3.0,
                20.0 * noise.uniform(),
                noise.uniform() - 0.5,
            ]
        })
        .collect();
    let mut acc = 0.0;
    for k in 0..5_000_000 {
        acc += e.decide(&s[k % 256]).unwrap()[1];
    }
    println!("{acc}");
}
