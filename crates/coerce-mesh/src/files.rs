//! Files every crate writes the same way: output paths checked before anything is replaced,
//! atomic writes (a temporary file beside the target, then a rename; the temporary is removed
//! when anything fails), several outputs committed together ([`Staged`]), content digests
//! (SHA-256) for records and checkpoints, and exclusive folder locks ([`FolderLock`]).

use crate::{MeshError, Result};
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};

fn io_err(path: &Path, source: std::io::Error) -> MeshError {
    MeshError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// Checks that `path` may be replaced by a regular file: absent, or a regular file. A symbolic
/// link, a directory, a FIFO, a socket or a device is refused (writing would replace the link
/// or the special file by a regular one, or block).
pub fn check_output(path: &Path) -> Result<()> {
    let md = match std::fs::symlink_metadata(path) {
        Ok(md) => md,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(io_err(path, e)),
    };
    let ft = md.file_type();
    let what = if ft.is_symlink() {
        "a symbolic link"
    } else if ft.is_dir() {
        "a directory"
    } else if ft.is_file() {
        return Ok(());
    } else {
        "a special file (FIFO, socket or device)"
    };
    Err(MeshError::Format {
        path: path.display().to_string(),
        msg: format!("is {what}; outputs are written only to regular files or new paths"),
    })
}

/// The temporary name of `path`'s next version: a hidden file in the same folder, named
/// after the target and the process.
fn temporary(path: &Path) -> PathBuf {
    let fname = path
        .file_name()
        .map(|f| f.to_string_lossy().to_string())
        .unwrap_or_default();
    path.with_file_name(format!(".{fname}.tmp{}", std::process::id()))
}

/// Writes `bytes` to a temporary file beside `path` (creating the folder) and returns its
/// path; on failure nothing is left behind.
fn stage(path: &Path, bytes: &[u8]) -> Result<PathBuf> {
    check_output(path)?;
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| io_err(dir, e))?;
    }
    let tmp = temporary(path);
    if let Err(e) = std::fs::write(&tmp, bytes) {
        let _ = std::fs::remove_file(&tmp);
        return Err(io_err(path, e));
    }
    Ok(tmp)
}

/// Writes `bytes` to `path` atomically: a temporary file in the same folder, then a rename.
/// `path` must be absent or a regular file ([`check_output`]); when the write or the rename
/// fails the temporary is removed and the old file is untouched.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let tmp = stage(path, bytes)?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        io_err(path, e)
    })
}

/// Outputs of one command written together: each [`Staged::add`] writes a temporary file,
/// [`Staged::commit`] renames them all into place. Dropped without a commit (an error on the
/// way), it removes the temporaries and no output changes.
#[derive(Default)]
pub struct Staged {
    files: Vec<(PathBuf, PathBuf)>,
}

impl Staged {
    /// Nothing staged yet.
    pub fn new() -> Staged {
        Staged::default()
    }

    /// Stages `bytes` as the next version of `path` (checked with [`check_output`]).
    pub fn add(&mut self, path: &Path, bytes: &[u8]) -> Result<()> {
        if self.files.iter().any(|(_, p)| p == path) {
            return Err(MeshError::Format {
                path: path.display().to_string(),
                msg: "named twice among one command's outputs".into(),
            });
        }
        let tmp = stage(path, bytes)?;
        self.files.push((tmp, path.to_path_buf()));
        Ok(())
    }

    /// Renames every staged file into place.
    pub fn commit(mut self) -> Result<()> {
        let files = std::mem::take(&mut self.files);
        for (k, (tmp, path)) in files.iter().enumerate() {
            if let Err(e) = std::fs::rename(tmp, path) {
                for (t, _) in &files[k..] {
                    let _ = std::fs::remove_file(t);
                }
                return Err(io_err(path, e));
            }
        }
        Ok(())
    }
}

impl Drop for Staged {
    fn drop(&mut self) {
        for (tmp, _) in &self.files {
            let _ = std::fs::remove_file(tmp);
        }
    }
}

/// SHA-256 of `bytes`, as 64 lower-case hex digits.
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// SHA-256 of a file's contents, as 64 lower-case hex digits.
pub fn sha256_file(path: &Path) -> Result<String> {
    let mut f = std::fs::File::open(path).map_err(|e| io_err(path, e))?;
    let mut h = Sha256::new();
    std::io::copy(&mut f, &mut h).map_err(|e| io_err(path, e))?;
    Ok(h.finalize().iter().map(|b| format!("{b:02x}")).collect())
}

/// An exclusive lock on a folder (a lock file in it, `DIR/.NAME.lock`, locked with the
/// operating system's advisory lock), held until dropped. A process killed while holding it releases it with its
/// open files, so a lock left by a crash never blocks the next run.
#[derive(Debug)]
pub struct FolderLock {
    _file: std::fs::File,
}

impl FolderLock {
    /// Takes the lock `name` of `dir` (creating the folder) for `what`, the job named in the
    /// error when another process holds it. Jobs that may run side by side in one folder
    /// (the shards of a data set) take locks of different names.
    pub fn acquire(dir: &Path, name: &str, what: &str) -> Result<FolderLock> {
        std::fs::create_dir_all(dir).map_err(|e| io_err(dir, e))?;
        let p = dir.join(format!(".{name}.lock"));
        let file = std::fs::OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&p)
            .map_err(|e| io_err(&p, e))?;
        match file.try_lock() {
            Ok(()) => Ok(FolderLock { _file: file }),
            Err(std::fs::TryLockError::WouldBlock) => Err(MeshError::Format {
                path: dir.display().to_string(),
                msg: format!(
                    "another process is writing into this folder ({what}); wait for it or use another folder"
                ),
            }),
            Err(std::fs::TryLockError::Error(e)) => Err(io_err(&p, e)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("coerce-files-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn symlink_output_is_refused_and_its_target_kept() {
        let d = scratch("symlink");
        std::fs::write(d.join("target"), b"keep").unwrap();
        std::os::unix::fs::symlink(d.join("target"), d.join("link")).unwrap();
        let e = write_atomic(&d.join("link"), b"new")
            .unwrap_err()
            .to_string();
        assert!(e.contains("symbolic link"), "{e}");
        assert_eq!(std::fs::read(d.join("target")).unwrap(), b"keep");
        assert!(std::fs::symlink_metadata(d.join("link"))
            .unwrap()
            .file_type()
            .is_symlink());
        assert!(check_output(Path::new("/dev/null")).is_err());
        assert!(check_output(&d).is_err());
    }

    #[test]
    fn staged_outputs_appear_together_or_not_at_all() {
        let d = scratch("staged");
        let mut s = Staged::new();
        s.add(&d.join("a.txt"), b"a").unwrap();
        assert!(!d.join("a.txt").exists());
        // a second output that cannot be written (its parent is a file): nothing appears
        std::fs::write(d.join("file"), b"").unwrap();
        assert!(s.add(&d.join("file/b.txt"), b"b").is_err());
        drop(s);
        let left: Vec<_> = std::fs::read_dir(&d).unwrap().collect();
        assert_eq!(left.len(), 1, "temporaries left behind: {left:?}");
        let mut s = Staged::new();
        s.add(&d.join("a.txt"), b"a").unwrap();
        s.add(&d.join("b.txt"), b"b").unwrap();
        s.commit().unwrap();
        assert_eq!(std::fs::read(d.join("b.txt")).unwrap(), b"b");
    }

    #[test]
    fn failed_rename_leaves_no_temporary() {
        let d = scratch("rename");
        // the target is a non-empty directory: refused before anything is written
        std::fs::create_dir_all(d.join("out/x")).unwrap();
        assert!(write_atomic(&d.join("out"), b"x").is_err());
        let names: Vec<String> = std::fs::read_dir(&d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
            .collect();
        assert_eq!(names, vec!["out".to_string()]);
    }

    #[test]
    fn second_lock_on_a_folder_is_refused_until_the_first_is_dropped() {
        let d = scratch("lock");
        let a = FolderLock::acquire(&d, "job", "test").unwrap();
        let e = FolderLock::acquire(&d, "job", "test")
            .unwrap_err()
            .to_string();
        assert!(e.contains("another process"), "{e}");
        // a lock of another name is another job's
        FolderLock::acquire(&d, "other", "test").unwrap();
        drop(a);
        FolderLock::acquire(&d, "job", "test").unwrap();
    }

    #[test]
    fn sha256_of_abc_is_the_standard_one() {
        assert_eq!(
            sha256_hex(b"abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }
}
