"""urma: onboard any legged robot and train one locomotion policy for all of them."""

__version__ = "0.1.0"
