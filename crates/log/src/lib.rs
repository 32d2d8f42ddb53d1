//! rcssserver log readers and writers (in progress).
