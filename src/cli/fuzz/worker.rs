//! Cases run in a child process, so that a stack overflow, an abort on the
//! memory limit or a case that never ends is seen and survived: the parent
//! writes each case to the child's stdin (a length, then the bytes) and
//! waits at most the time limit for its one-line answer on stdout.

use super::Memory;
use super::targets::{self, Fixtures, Target};
use std::io::{BufRead, BufReader, Read, Write};
use std::path::Path;
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{Receiver, RecvTimeoutError, channel};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// How one case ended.
#[derive(Debug)]
pub enum Outcome {
    /// Done, in this many microseconds, with this peak of heap bytes.
    Passed { micros: u64, peak: u64 },
    /// A panic or a finding of the target (an internal error, an unreadable export).
    Failed {
        micros: u64,
        peak: u64,
        message: String,
    },
    /// No answer within the time limit; the child was killed.
    Timeout,
    /// The child died: a stack overflow, the memory limit, a signal.
    Died(String),
}

/// The child's side: answers cases from stdin until stdin closes.
pub fn serve(target: Target, root: &Path, memory: Memory) -> u8 {
    let fixtures = match Fixtures::load(root) {
        Ok(f) => f,
        Err(message) => {
            fail!("the fuzz fixtures: {message}");
            return crate::cli::USAGE;
        }
    };
    let panic_message = Arc::new(Mutex::new(String::new()));
    let hook_message = Arc::clone(&panic_message);
    std::panic::set_hook(Box::new(move |info| {
        if let Ok(mut m) = hook_message.lock() {
            *m = info.to_string().replace('\n', " ");
        }
    }));
    let mut stdin = std::io::stdin().lock();
    let mut stdout = std::io::stdout().lock();
    loop {
        let mut length = [0u8; 4];
        if stdin.read_exact(&mut length).is_err() {
            return crate::cli::OK;
        }
        let mut case = vec![0u8; u32::from_le_bytes(length) as usize];
        if stdin.read_exact(&mut case).is_err() {
            return crate::cli::OK;
        }
        (memory.reset_peak)();
        let base = (memory.current)();
        let start = std::time::Instant::now();
        let result = std::panic::catch_unwind(|| targets::run(target, &case, &fixtures));
        let micros = start.elapsed().as_micros() as u64;
        let peak = (memory.peak)().saturating_sub(base) as u64;
        let line = match result {
            Ok(Ok(())) => format!("ok {micros} {peak}"),
            Ok(Err(message)) => format!("fail {micros} {peak} {}", message.replace('\n', " ")),
            Err(_) => {
                let message = panic_message.lock().map(|m| m.clone()).unwrap_or_default();
                format!("fail {micros} {peak} panic: {message}")
            }
        };
        if writeln!(stdout, "{line}")
            .and_then(|()| stdout.flush())
            .is_err()
        {
            return crate::cli::OK;
        }
    }
}

/// The parent's handle on one child.
pub struct Worker {
    target: Target,
    root: std::path::PathBuf,
    running: Option<Running>,
}

struct Running {
    child: Child,
    stdin: ChildStdin,
    answers: Receiver<String>,
    stderr: Arc<Mutex<Vec<u8>>>,
}

impl Worker {
    pub fn new(target: Target, root: &Path) -> Worker {
        Worker {
            target,
            root: root.to_path_buf(),
            running: None,
        }
    }

    fn spawn(&self) -> std::io::Result<Running> {
        let mut child = Command::new(std::env::current_exe()?)
            .args(["--worker", self.target.name(), "--root"])
            .arg(&self.root)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()?;
        let stdin = child
            .stdin
            .take()
            .ok_or_else(|| std::io::Error::other("no stdin"))?;
        let stdout = child
            .stdout
            .take()
            .ok_or_else(|| std::io::Error::other("no stdout"))?;
        let mut err = child
            .stderr
            .take()
            .ok_or_else(|| std::io::Error::other("no stderr"))?;
        let (send, answers) = channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines() {
                let Ok(line) = line else { break };
                if send.send(line).is_err() {
                    break;
                }
            }
        });
        let stderr = Arc::new(Mutex::new(Vec::new()));
        let tail = Arc::clone(&stderr);
        std::thread::spawn(move || {
            let mut buffer = [0u8; 4096];
            while let Ok(n) = err.read(&mut buffer) {
                if n == 0 {
                    break;
                }
                if let Ok(mut t) = tail.lock() {
                    t.extend_from_slice(&buffer[..n]);
                    // Only the end says why a child died.
                    let excess = t.len().saturating_sub(8192);
                    t.drain(..excess);
                }
            }
        });
        Ok(Running {
            child,
            stdin,
            answers,
            stderr,
        })
    }

    /// Runs one case with a time limit.
    pub fn run(&mut self, case: &[u8], limit: Duration) -> std::io::Result<Outcome> {
        if self.running.is_none() {
            self.running = Some(self.spawn()?);
        }
        let Some(running) = self.running.as_mut() else {
            return Err(std::io::Error::other("no worker"));
        };
        let mut message = (case.len() as u32).to_le_bytes().to_vec();
        message.extend_from_slice(case);
        let sent = running
            .stdin
            .write_all(&message)
            .and_then(|()| running.stdin.flush());
        let answer = match sent {
            Ok(()) => running.answers.recv_timeout(limit),
            Err(_) => Err(RecvTimeoutError::Disconnected),
        };
        let outcome = match answer {
            Ok(line) => return Ok(parse(&line)),
            Err(RecvTimeoutError::Timeout) => Outcome::Timeout,
            Err(RecvTimeoutError::Disconnected) => Outcome::Died(String::new()),
        };
        let mut running = self
            .running
            .take()
            .ok_or_else(|| std::io::Error::other("no worker"))?;
        let _ = running.child.kill();
        let status = running.child.wait()?;
        // Let the stderr reader drain what the child wrote before it died.
        std::thread::sleep(Duration::from_millis(20));
        Ok(match outcome {
            Outcome::Died(_) => {
                let text = running
                    .stderr
                    .lock()
                    .map(|t| String::from_utf8_lossy(&t).into_owned())
                    .unwrap_or_default();
                Outcome::Died(why_it_died(&text, status))
            }
            other => other,
        })
    }
}

fn why_it_died(stderr: &str, status: std::process::ExitStatus) -> String {
    if stderr.contains("has overflowed its stack") {
        "stack overflow".into()
    } else if stderr.contains("memory allocation of") {
        format!("over the memory limit ({} GiB)", super::MEMORY_LIMIT >> 30)
    } else {
        let last = stderr.lines().last().unwrap_or("").trim();
        format!("the worker died ({status}): {last}")
    }
}

fn parse(line: &str) -> Outcome {
    let mut parts = line.splitn(4, ' ');
    let kind = parts.next().unwrap_or("");
    let micros = parts.next().and_then(|p| p.parse().ok()).unwrap_or(0);
    let peak = parts.next().and_then(|p| p.parse().ok()).unwrap_or(0);
    match kind {
        "ok" => Outcome::Passed { micros, peak },
        _ => Outcome::Failed {
            micros,
            peak,
            message: parts.next().unwrap_or(line).to_string(),
        },
    }
}
