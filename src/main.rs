fn main() -> std::process::ExitCode {
    bbfm::cli::main()
}
