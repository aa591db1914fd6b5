"""Worlds: scene templates (MJCF), procedural layouts, batched MJX models and physics."""
