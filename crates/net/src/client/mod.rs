//! goalmine's team as rcssserver clients.
