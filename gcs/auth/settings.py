"""Settings of operator authentication (:class:`AuthSettings`) — a section of the ground
station's configuration (``GCSSettings.auth``; environment ``GCS_AUTH__*``)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field

__all__ = ["AuthSettings"]


class AuthSettings(BaseModel):
    """Accounts, sessions, API tokens and login rate limiting. Times in seconds."""

    session_idle_s: float = Field(8 * 3600.0, gt=0, description="a session unused this long ends")
    session_max_s: float = Field(24 * 3600.0, gt=0, description="a session ends this long after login, whatever")
    cookie_name: str = Field("gcs_session", pattern=r"^[A-Za-z0-9_\-]{1,64}$")
    cookie_secure: Literal["auto", "always", "never"] = Field(
        "auto", description="Secure flag of the session cookie: auto = when the request came over https")
    token_max_days: float = Field(365.0, gt=0, description="longest lifetime of an API token, days")
    login_max_failures: int = Field(5, ge=1, description="failed logins of one user name from one client (or "
                                    "device) before that pair is locked out; 4x this per client over all names")
    login_window_s: float = Field(900.0, gt=0, description="failures older than this are forgotten")
    login_lockout_s: float = Field(60.0, gt=0, description="first lockout; doubles with every further failure")
    login_lockout_max_s: float = Field(3600.0, gt=0)
    login_user_max_failures: int = Field(50, ge=1, description="failed logins of one user name from anywhere "
                                         "before its attempts (without a device cookie) are slowed down")
    login_user_backoff_s: float = Field(5.0, gt=0, description="first delay of that global per-user backoff; "
                                        "doubles with every further failure")
    login_user_backoff_max_s: float = Field(300.0, gt=0)
    login_device_days: float = Field(30.0, gt=0, description="lifetime of the device cookie a successful login "
                                     "sets (it exempts the browser from the global per-user backoff)")
    login_max_concurrent_hashes: int = Field(2, ge=1, le=64, description="argon2 verifications at once (each "
                                             "argon2_memory_kib); logins beyond get 503 without hashing")
    argon2_time_cost: int = Field(3, ge=1, le=20)
    argon2_memory_kib: int = Field(65536, ge=8, le=4 * 1024 * 1024)
    argon2_parallelism: int = Field(4, ge=1, le=64)
    cache_s: float = Field(2.0, ge=0, description="authenticated tokens/sessions cached this long per process "
                           "(a revocation on another GCS process takes effect within this time)")
    bootstrap_admin: bool = Field(True, description="with no operator account yet, create 'admin' with a random "
                                  "password written to DATA_DIR/initial-admin-password (mode 0600)")
    key_rotation_grace_s: float = Field(3600.0, ge=0, description="after a vehicle key rotation the old key is "
                                        "still accepted this long, s")
