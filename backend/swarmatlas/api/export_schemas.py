"""Schemas of the robot exports (controllers on a differential-drive robot)."""

from __future__ import annotations

from pydantic import BaseModel, Field


class RobotPublic(BaseModel):
    """A differential-drive robot's limits: lengths in metres, wheel speeds in rad/s."""

    name: str = Field(description="a preset's name, or 'custom'")
    wheel_radius: float = Field(description="metres")
    wheel_base: float = Field(description="metres between the two wheels")
    max_wheel_speed: float = Field(description="rad/s of a wheel; faster commands saturate")
    dead_zone: float = Field(description="rad/s; smaller wheel speeds do not turn the wheel")
    speed_scale: float = Field(description="rad/s a controller value of 1.0 commands")


class ControllerEntryPublic(BaseModel):
    """One type's wheel command for one sensor state, on the robot."""

    type: str = Field(description="A or B")
    sensor: int = Field(description="0: the sensor sees nothing; 1: it sees an agent")
    genes: list[str] = Field(description="the genome's genes of the left and right wheel")
    command_left: float = Field(description="the gene, a normalised wheel speed in [-1, 1]")
    command_right: float
    wheel_left: float = Field(description="commanded wheel speed, rad/s")
    wheel_right: float
    realised_left: float = Field(description="after saturation and the dead zone, rad/s")
    realised_right: float
    v: float = Field(description="forward speed, m/s")
    omega: float = Field(description="turn rate, rad/s, counter-clockwise positive")
    sim_v: float = Field(description="the simulator's speed, px per tick")
    sim_omega: float = Field(description="the simulator's turn rate, rad per tick, clockwise")
    warnings: list[str] = Field(description="dead zone or speed limit, one sentence each")


class ControllersPublic(BaseModel):
    """Both types' controllers of a genome on a robot (entries: A off, A on, B off, B on)."""

    genome: list[float]
    robot: RobotPublic
    entries: list[ControllerEntryPublic]
    warning_count: int = Field(description="how many warnings the entries carry in all")
